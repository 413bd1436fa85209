# minnorm::experiments: the experiment drivers and report writers behind the apps (headers in
# include/minnorm_experiments), compiled once and linked into the apps; not installed. The RABBIT reports need
# the Bullet part and are left out when it is not built.
set(minnorm_experiment_sources pendulum_learners.cpp pendulum_evaluation.cpp pendulum_controller_conversion.cpp
  pendulum_training.cpp pendulum_controller_file.cpp learner_comparison.cpp)
if(TARGET minnorm_bullet)
  list(APPEND minnorm_experiment_sources rabbit_report.cpp walk_report.cpp robustness_report.cpp)
endif()
minnorm_compiled_library(experiments ${minnorm_experiment_sources})
if(TARGET minnorm_bullet)
  target_link_libraries(minnorm_experiments PUBLIC minnorm::bullet)
endif()
