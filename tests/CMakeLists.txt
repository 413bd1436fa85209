# One executable per tested header, mirroring include/: tests/<dir>/<name>_test.cpp.
# A test whose first lines contain "// label: slow" is labelled slow (ctest -LE slow skips it).
file(GLOB_RECURSE minnorm_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER minnorm_tests EXCLUDE REGEX "/consumer/")
foreach(src ${minnorm_tests})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  get_filename_component(dir ${rel} DIRECTORY)
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "/" "_" prefix "${dir}")
  set(target ${prefix}_${name})
  file(STRINGS ${src} slow REGEX "^// label: slow")
  if(slow AND MINNORM_SANITIZE)
    continue()  # the sanitized run skips slow tests, so do not spend its build time on them
  endif()
  add_executable(${target} ${src})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  minnorm_link_for_source(${target} ${src})
  if(NOT ${target}_SKIPPED)
    add_test(NAME ${prefix}/${name} COMMAND ${target})
    if(slow)
      set_tests_properties(${prefix}/${name} PROPERTIES LABELS slow)
    endif()
  endif()
endforeach()

# Packaging cannot rot: install to a scratch prefix, then configure and build a consumer with
# find_package, and another with add_subdirectory.
add_test(NAME packaging/find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DMODE=find_package -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME packaging/add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_subdir
          -DMODE=add_subdirectory -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(packaging/find_package packaging/add_subdirectory PROPERTIES TIMEOUT 300)

# libFuzzer targets (clang only): tests/fuzz/CMakeLists.txt, built with -DMINNORM_FUZZ=ON.
if(MINNORM_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# Bad input to the apps: a one-line error and exit code 2.
if(MINNORM_BUILD_APPS)
  set(minnorm_bad_inputs
    "train_pendulum|--bogus"
    "train_pendulum|--epochs|abc"
    "train_pendulum|--lambda|-1"
    "train_pendulum|--learner|sgd"
    "train_pendulum|--learner|pg|--rollouts|51"
    "train_pendulum|--out|/proc/minnorm_no_such_dir"
    "train_rabbit|--bogus"
    "train_rabbit|--lambda|-1"
    "train_rabbit|--torque-limit|0"
    "simulate_rabbit|--controller|learned|--policy|/nonexistent/policy.ckpt"
    "simulate_rabbit|--controller|learned"
    "simulate_rabbit|--mass-scale|abc"
    "robustness_rabbit|--bogus"
    "robustness_rabbit|--threads|0"
    "bench_controllers|--bogus"
    "bench_controllers|--policy|/nonexistent/policy.ckpt"
    "compare_learners|--bogus"
    "compare_learners|--learners|pg,sgd"
    "compare_learners|--seeds|0"
    "compare_learners|--data-seconds|0.01"
    "train_pendulum|--evaluate|/nonexistent/policy.ckpt"
    "train_pendulum|--preset|fast")
  set(i 0)
  foreach(case ${minnorm_bad_inputs})
    string(REPLACE "|" ";" args "${case}")
    list(POP_FRONT args app)
    if(TARGET ${app} AND NOT ${app}_SKIPPED)
      math(EXPR i "${i} + 1")
      add_test(NAME apps/${app}_bad_input_${i}
        COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:${app}>;${args}" -DEXPECTED=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_exit.cmake)
    endif()
  endforeach()
endif()

# Smoke runs of the apps with small budgets (examples that cannot rot).
if(MINNORM_BUILD_APPS AND TARGET train_pendulum AND NOT train_pendulum_SKIPPED)
  add_test(NAME apps/train_pendulum_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:train_pendulum>;--epochs;60;--oracle-states;300;--test-states;2000;--stabilize-states;3;--centres;8;--quiet"
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_pendulum
            "-DFILES=summary.json;controller_eval.csv;learning_curve.csv;learning_curve.svg;trajectories.csv;trajectories.svg;policy.ckpt"
            "-DKEYS=R;R_total;violation_fraction;stabilized_fraction;loss;oracle_loss;loss_gap;R_model_only;R_total_model_only;violation_fraction_model_only;stabilized_fraction_model_only;R_oracle;R_total_oracle;data_seconds;env_steps;wall_seconds;learner;basis;seed;rbf;lambda;dt;converged_fraction;figure_max_q_deviation;policy_file"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()
if(MINNORM_BUILD_APPS AND TARGET compare_learners AND NOT compare_learners_SKIPPED)
  add_test(NAME apps/compare_learners_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:compare_learners>;--data-seconds;10;--dt;0.05;--lambda;10;--seeds;2;--centres;20;--test-states;500;--oracle-states;300;--eval-states;200;--curve-points;4;--quiet"
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_compare_learners
            "-DFILES=summary.json;compare_learners.csv;compare_learners.svg"
            "-DKEYS=seeds;data_seconds;wall_seconds;cpu_seconds;oracle_loss;R_total_oracle;pg_rbf;ars_structured;sac_rbf;fit_rbf;R_total_median;loss_gap_median;paper_R"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()
if(MINNORM_BUILD_APPS AND TARGET train_swingup)
  add_test(NAME apps/train_swingup_smoke
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:train_swingup>;--env-steps;1500" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_swingup
            "-DFILES=summary.json;learning_curve.csv;learning_curve.svg" "-DKEYS=eval_return_mean;eval_return_std;env_steps;wall_seconds"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/smoke.cmake)
endif()

# The controller train_pendulum saves reproduces its own evaluation when train_pendulum --evaluate loads it.
if(MINNORM_BUILD_APPS AND TARGET train_pendulum AND NOT train_pendulum_SKIPPED)
  add_test(NAME apps/pendulum_policy_roundtrip
    COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:train_pendulum> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pendulum_roundtrip
            -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/pendulum_policy_roundtrip.cmake)
endif()

# The policy train_rabbit saves reproduces its own evaluation when simulate_rabbit loads it.
if(MINNORM_BUILD_APPS AND TARGET train_rabbit AND TARGET simulate_rabbit AND NOT train_rabbit_SKIPPED
   AND NOT simulate_rabbit_SKIPPED)
  add_test(NAME apps/rabbit_policy_roundtrip
    COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:train_rabbit> -DSIMULATE=$<TARGET_FILE:simulate_rabbit> -DSTEPS=4
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rabbit_roundtrip -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/rabbit_policy_roundtrip.cmake)
endif()
