# train_rabbit (tiny budget) saves policy.ckpt; simulate_rabbit --controller learned --policy on it, from
# the same start, must reproduce the learned controller's evaluation in train_rabbit's summary.json.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TRAIN} --env-steps 1500 --eval-steps ${STEPS} --eval-interval 100000 --quiet --out ${OUT}/train
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "train_rabbit failed (${rc})\n${out}\n${err}")
endif()
file(READ ${OUT}/train/summary.json train)
string(JSON start GET "${train}" eval_start_seed)
string(JSON limit GET "${train}" residual_limit)
execute_process(COMMAND ${SIMULATE} --controller learned --policy ${OUT}/train/policy.ckpt --residual-limit ${limit}
                        --mass-scale 2 --steps ${STEPS} --seed ${start} --out ${OUT}/sim
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate_rabbit failed (${rc})\n${out}\n${err}")
endif()
file(READ ${OUT}/sim/summary.json sim)
foreach(k steps_walked fell torque_rms tracking_error_rms mean_speed)
  string(JSON a GET "${train}" learned ${k})
  string(JSON b GET "${sim}" ${k})
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${k}: train_rabbit's evaluation says ${a}, simulate_rabbit --policy says ${b}")
  endif()
  message(STATUS "${k}: ${a} == ${b}")
endforeach()
