# Run by ctest: install this build (libraries, Bullet part, apps, models) into a scratch prefix, then check what a
# user gets there: the installed app's default --model is the installed one; a consumer project finds
# minnorm COMPONENTS bullet, links minnorm::bullet and walks RABBIT; an unknown component fails with its name.
file(REMOVE_RECURSE ${BINARY_DIR})
set(prefix ${BINARY_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} OUTPUT_QUIET RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} failed (is everything built?)")
endif()
foreach(f bin/simulate_rabbit share/minnorm/models/rabbit.urdf share/minnorm/models/rabbit_gait.txt
          include/minnorm/minnorm.hpp include/minnorm_bullet/walk.hpp lib/cmake/minnorm/minnormBulletTargets.cmake
          lib/cmake/minnorm/FindBulletFloat64.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

execute_process(COMMAND ${prefix}/bin/simulate_rabbit --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
string(FIND "${help}" "${prefix}/share/minnorm/models/rabbit.urdf" at)
if(rc OR at EQUAL -1)
  message(FATAL_ERROR "the installed simulate_rabbit's default --model is not the installed file:\n${help}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/build_and_run.cmake)
minnorm_build_and_run_consumer(${SOURCE_DIR}/tests/consumer/bullet ${BINARY_DIR}/consumer bullet_consumer
  "the Bullet consumer" -DCMAKE_PREFIX_PATH=${prefix})

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer/unknown_component -B ${BINARY_DIR}/unknown
                -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} OUTPUT_VARIABLE out ERROR_VARIABLE err
                RESULT_VARIABLE rc)
string(FIND "${out}${err}" "unknown component 'bogus'" at)
if(NOT rc OR at EQUAL -1)
  message(FATAL_ERROR "find_package(minnorm COMPONENTS bogus) did not fail naming the component (rc ${rc}):\n${out}${err}")
endif()
