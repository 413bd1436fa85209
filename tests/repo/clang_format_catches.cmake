# clang_format.cmake can fail: on a scratch tree with the repository's .clang-format it must fail naming a file laid
# out otherwise, and pass once clang-format has laid it out.
# Usage: cmake -DSOURCE_DIR=<repository> -DWORKDIR=<scratch folder> -DCLANG_FORMAT=<program> -P clang_format_catches.cmake
cmake_policy(VERSION 3.20)
set(checker ${CMAKE_CURRENT_LIST_DIR}/clang_format.cmake)
file(REMOVE_RECURSE ${WORKDIR})
file(COPY ${SOURCE_DIR}/.clang-format DESTINATION ${WORKDIR})
file(WRITE ${WORKDIR}/src/a.cpp "int  main( ) {return   0;}\n")
file(WRITE ${WORKDIR}/include/ok.hpp "#pragma once\n")
function(run out_rc out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORKDIR} -DCLANG_FORMAT=${CLANG_FORMAT} -DMIN_FILES=2
                          -P ${checker} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_text} "${o}${e}" PARENT_SCOPE)
endfunction()
run(rc text)
string(FIND "${text}" "src/a.cpp" at)
string(FIND "${text}" "ok.hpp" ok_at)
if(rc EQUAL 0 OR at EQUAL -1 OR NOT ok_at EQUAL -1)
  message(FATAL_ERROR "clang_format.cmake did not refuse exactly the misformatted file:\n${text}")
endif()
execute_process(COMMAND ${CLANG_FORMAT} -i --style=file ${WORKDIR}/src/a.cpp WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc)
run(rc text)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang_format.cmake failed a formatted tree:\n${text}")
endif()
message(STATUS "clang_format.cmake catches a misformatted file and passes it formatted")
