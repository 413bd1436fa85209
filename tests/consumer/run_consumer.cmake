# Run by ctest: build a consumer project against minnorm, then run it (it exits non-zero on failure).
# Header-only core (no compiled parts, no Bullet) at -O1: this checks packaging, so keep it quick.
file(REMOVE_RECURSE ${BINARY_DIR})
if(MODE STREQUAL "find_package")
  set(prefix ${BINARY_DIR}/prefix)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}/minnorm -DCMAKE_CXX_COMPILER=${CXX}
                  -DMINNORM_BUILD_TESTS=OFF -DMINNORM_BUILD_APPS=OFF -DMINNORM_WITH_BULLET=OFF -DMINNORM_BUILD_LIBS=OFF
                  -DCMAKE_INSTALL_PREFIX=${prefix} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "configuring minnorm for install failed")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR}/minnorm RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "installing minnorm failed")
  endif()
  set(extra -DCMAKE_PREFIX_PATH=${prefix})
else()
  set(extra -DMINNORM_SOURCE_DIR=${SOURCE_DIR})
endif()
include(${CMAKE_CURRENT_LIST_DIR}/build_and_run.cmake)
minnorm_build_and_run_consumer(${SOURCE_DIR}/tests/consumer ${BINARY_DIR}/consumer consumer "the consumer (${MODE})" ${extra})
