# train_rabbit (tiny budget) saves policy.ckpt; simulate_rabbit --controller learned --policy on it, from
# the same start and without --residual-limit (the file records its bound), must reproduce the learned controller's
# evaluation in train_rabbit's summary.json; a --residual-limit that disagrees with the file is refused (exit 2).
# Two copies of the policy side by side in one folder are two controllers of walk_study's report, not one, each
# with the file's bound.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TRAIN} --env-steps 1500 --eval-steps ${STEPS} --eval-interval 100000 --quiet --out ${OUT}/train
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "train_rabbit failed (${rc})\n${out}\n${err}")
endif()
file(READ ${OUT}/train/summary.json train)
string(JSON start GET "${train}" eval_start_seed)
string(JSON limit GET "${train}" residual_limit)
execute_process(COMMAND ${SIMULATE} --controller learned --policy ${OUT}/train/policy.ckpt
                        --mass-scale 2 --steps ${STEPS} --seed ${start} --out ${OUT}/sim
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate_rabbit failed (${rc})\n${out}\n${err}")
endif()
file(READ ${OUT}/sim/summary.json sim)
foreach(k steps_walked fell torque_rms tracking_error_rms mean_speed residual_limit)
  if(k STREQUAL "residual_limit")
    set(a ${limit})
  else()
    string(JSON a GET "${train}" learned ${k})
  endif()
  string(JSON b GET "${sim}" ${k})
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${k}: train_rabbit's evaluation says ${a}, simulate_rabbit --policy says ${b}")
  endif()
  message(STATUS "${k}: ${a} == ${b}")
endforeach()

math(EXPR other "${limit} + 1")
execute_process(COMMAND ${SIMULATE} --controller learned --policy ${OUT}/train/policy.ckpt --residual-limit ${other}
                        --mass-scale 2 --steps 1 --out ${OUT}/sim_other
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "trained with residual bound ${limit} N m, not the ${other}")
  message(FATAL_ERROR "simulate_rabbit --residual-limit ${other} on a policy of ${limit}: exit ${rc}\n${err}")
endif()
message(STATUS "a disagreeing --residual-limit: ${err}")

file(MAKE_DIRECTORY ${OUT}/kept)
file(COPY_FILE ${OUT}/train/policy.ckpt ${OUT}/kept/seed_a.ckpt)
file(COPY_FILE ${OUT}/train/policy.ckpt ${OUT}/kept/seed_b.ckpt)
execute_process(COMMAND ${WALK_STUDY} --policy ${OUT}/kept/seed_a.ckpt,${OUT}/kept/seed_b.ckpt --controllers learned
                        --starts 1 --steps 2 --threads 1 --quiet --out ${OUT}/study
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "walk_study failed (${rc})\n${out}\n${err}")
endif()
file(READ ${OUT}/study/summary.json study)
string(JSON n LENGTH "${study}" controllers)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "walk_study --policy seed_a.ckpt,seed_b.ckpt (one folder): ${n} controllers in summary.json")
endif()
foreach(name "learned seed_a" "learned seed_b")
  string(JSON steps ERROR_VARIABLE missing GET "${study}" controllers "${name}" median_steps)
  if(missing)
    message(FATAL_ERROR "walk_study's summary.json has no controller '${name}': ${missing}")
  endif()
  string(JSON bound GET "${study}" controllers "${name}" residual_limit)
  if(NOT bound EQUAL limit)
    message(FATAL_ERROR "walk_study: '${name}' walked with residual bound ${bound}, the file records ${limit}")
  endif()
endforeach()
message(STATUS "walk_study: two policies of one folder, two controllers")
