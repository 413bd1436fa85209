# minnorm::experiments: the experiment drivers and report writers behind the apps (headers in
# include/minnorm_experiments), compiled once and linked into the apps; not installed. The RABBIT reports are a
# library of their own, minnorm::experiments_rabbit, built with the Bullet part: the pendulum apps need no Bullet.
minnorm_compiled_library(experiments pendulum_learners.cpp pendulum_evaluation.cpp pendulum_controller_conversion.cpp
  pendulum_training.cpp pendulum_controller_file.cpp learner_comparison.cpp)
if(TARGET minnorm_bullet)
  minnorm_compiled_library(experiments_rabbit rabbit_report.cpp rabbit_restarts.cpp walk_report.cpp
    robustness_report.cpp)
  target_link_libraries(minnorm_experiments_rabbit PUBLIC minnorm::experiments minnorm::bullet)
endif()
