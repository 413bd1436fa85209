# The tree follows .clang-format: every C++ file under include, src, apps and tests is left unchanged by
# clang-format (the version .clang-format was written for; another version may lay code out otherwise). Fails
# naming the files that differ. Usage: cmake -DSOURCE_DIR=<repository> -DCLANG_FORMAT=<program> [-DMIN_FILES=n]
# -P clang_format.cmake (MIN_FILES, default 50: fewer files found means a wrong SOURCE_DIR).
cmake_policy(VERSION 3.20)
if(NOT SOURCE_DIR OR NOT CLANG_FORMAT)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<repository> -DCLANG_FORMAT=<program> -P clang_format.cmake")
endif()
file(GLOB_RECURSE files LIST_DIRECTORIES false "${SOURCE_DIR}/include/*.hpp" "${SOURCE_DIR}/src/*.hpp"
     "${SOURCE_DIR}/src/*.cpp" "${SOURCE_DIR}/apps/*.cpp" "${SOURCE_DIR}/tests/*.hpp" "${SOURCE_DIR}/tests/*.cpp")
list(FILTER files EXCLUDE REGEX "/tests/fuzz/corpus_[^/]*/")
list(LENGTH files n)
if(NOT DEFINED MIN_FILES)
  set(MIN_FILES 50)
endif()
if(n LESS MIN_FILES)
  message(FATAL_ERROR "clang_format: only ${n} files under ${SOURCE_DIR}: wrong SOURCE_DIR?")
endif()
# One clang-format for all files (a process per file took 20 s of CI): it names each file it would change.
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${files}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${SOURCE_DIR})
set(bad "")
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]*\\.(hpp|cpp):[0-9]+:[0-9]+: (error|warning)" hits "${err}")
  set(named "")
  foreach(h ${hits})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: (error|warning)$" "" f "${h}")
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
    if(NOT rel IN_LIST named)
      list(APPEND named "${rel}")
      string(APPEND bad "\n  ${rel}")
    endif()
  endforeach()
  if(bad STREQUAL "")
    set(bad "\n  (clang-format failed without naming a file: ${err})")
  endif()
endif()
if(bad)
  message(FATAL_ERROR "clang_format: these files are not laid out as .clang-format says (run "
                      "`${CLANG_FORMAT} -i FILE`):${bad}")
endif()
message(STATUS "clang_format: ${n} files follow .clang-format")
