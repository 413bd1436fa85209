# minnorm_build_and_run_consumer(SOURCE BUILD EXE WHAT args...): configure the consumer project SOURCE into BUILD
# (-O1: these tests check packaging, so keep them quick) with the extra cache args, build it, run BUILD/EXE;
# any failure ends the script with a message naming WHAT.
function(minnorm_build_and_run_consumer source build exe what)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${source} -B ${build} -DCMAKE_CXX_COMPILER=${CXX}
                  -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1" ${ARGN} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "configuring ${what} failed")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "building ${what} failed")
  endif()
  execute_process(COMMAND ${build}/${exe} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${what} failed: ${rc}")
  endif()
endfunction()
