# One namespace scheme (docs/architecture.md, "Namespaces"): every header and compiled source opens, at the top
# level, only its folder's namespace (its internals may nest `detail`, `<something>_detail` or an anonymous
# namespace in it, or open <namespace>::detail). Fails naming
# file:line and the namespace expected. Usage: cmake -DSOURCE_DIR=<repository> [-DMIN_FILES=n] -P namespaces.cmake
# (MIN_FILES, default 50: fewer files found means a wrong SOURCE_DIR).
cmake_policy(VERSION 3.20)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<repository> -P namespaces.cmake")
endif()
# folder (relative to SOURCE_DIR) -> namespace
set(scheme
  "include/minnorm/core=minnorm" "include/minnorm/clf=minnorm" "include/minnorm/control=minnorm"
  "include/minnorm/loss=minnorm" "include/minnorm/policy=minnorm" "include/minnorm/learn=minnorm"
  "include/minnorm/systems=minnorm" "include/minnorm/eval=minnorm" "include/minnorm/nn=minnorm::nn"
  "include/minnorm/io=minnorm::io" "include/minnorm/rabbit=minnorm::rabbit" "src/rabbit=minnorm::rabbit"
  "include/minnorm_bullet=minnorm::bullet" "src/bullet=minnorm::bullet"
  "include/minnorm_experiments=minnorm::experiments" "src/experiments=minnorm::experiments")
set(bad "")
set(checked 0)
file(GLOB_RECURSE files LIST_DIRECTORIES false "${SOURCE_DIR}/include/*.hpp" "${SOURCE_DIR}/src/*.hpp"
     "${SOURCE_DIR}/src/*.cpp")
foreach(f ${files})
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
  get_filename_component(dir "${rel}" DIRECTORY)
  set(expected "")
  foreach(entry ${scheme})
    string(REPLACE "=" ";" pair "${entry}")
    list(GET pair 0 folder)
    list(GET pair 1 ns)
    if(dir STREQUAL folder)
      set(expected ${ns})
    endif()
  endforeach()
  if(expected STREQUAL "")
    if(NOT rel STREQUAL "include/minnorm/minnorm.hpp")  # the umbrella header opens no namespace
      string(APPEND bad "\n  ${rel}: a folder the scheme does not name")
    endif()
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  # One list entry per line: brackets and semicolons would make CMake merge or split entries.
  file(READ "${f}" text)
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(n 0)
  set(opened OFF)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "^namespace ([A-Za-z_:]+) {")
      set(ns "${CMAKE_MATCH_1}")
      if(ns STREQUAL expected OR ns MATCHES "^${expected}::[a-z_]*detail$")
        set(opened ON)
      elseif(NOT (ns MATCHES "^${expected}::[a-z_]*detail$" OR (opened AND ns MATCHES "^[a-z_]*detail$")))
        string(APPEND bad "\n  ${rel}:${n}: namespace ${ns}, expected ${expected}")
      endif()
    endif()
  endforeach()
  if(NOT opened)
    string(APPEND bad "\n  ${rel}: opens no top-level namespace, expected ${expected}")
  endif()
endforeach()
if(NOT DEFINED MIN_FILES)
  set(MIN_FILES 50)
endif()
if(checked LESS MIN_FILES)
  message(FATAL_ERROR "namespaces: only ${checked} files checked under ${SOURCE_DIR}: wrong SOURCE_DIR?")
endif()
if(bad)
  message(FATAL_ERROR "namespaces: files outside the scheme:${bad}")
endif()
message(STATUS "namespaces: ${checked} files follow the scheme")
