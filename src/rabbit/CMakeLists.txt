# minnorm::rabbit: the compiled RABBIT model, gait, HZD outputs, controllers and reference simulator
# (headers in include/minnorm/rabbit/). Eigen only. The text readers gait_file.hpp and urdf_model.hpp
# stay header-only: only tests use them, and the fuzz targets need them compiled with instrumentation.
minnorm_compiled_library(rabbit
  model.cpp
  planar_dynamics.cpp
  impact.cpp
  gait.cpp
  hzd.cpp
  controllers.cpp
  hybrid_sim.cpp)
