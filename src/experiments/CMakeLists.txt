# minnorm::experiments: the experiment drivers behind the apps (Eigen only), compiled once.
minnorm_compiled_library(experiments
  pendulum_learners.cpp pendulum_evaluation.cpp pendulum_controller_conversion.cpp pendulum_training.cpp
  pendulum_memory.cpp pendulum_controller_file.cpp learner_comparison.cpp)
