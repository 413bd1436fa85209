# minnorm::experiments: the experiment drivers behind the apps (Eigen only), compiled once.
minnorm_compiled_library(experiments pendulum_experiment.cpp pendulum_controller_file.cpp learner_comparison.cpp)
