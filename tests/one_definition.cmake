# Run after a test program is linked (tests/CMakeLists.txt links the test files of a folder into one program).
# Two of its test files must not both define a template or inline function, or a class with inline members, under
# the same name outside the headers' namespaces: such definitions are weak symbols, and the linker keeps one copy
# for every file, silently, so one test would run the other's helper (ld reports only strong duplicates). The
# headers' names are shared by every file on purpose: the namespaces our headers declare (NAMESPACES: minnorm,
# minnorm_test of check.hpp, ...), Eigen's, the standard library's and Bullet's bt* names are allowed; so are
# global operators (Bullet's operators on its bt* classes are global).
# NM: the nm program; OBJECTS: the program's objects (a ;-list); PROGRAM: the program's file, removed on failure
# (else the next build would find it up to date and skip this check).
cmake_policy(VERSION 3.20)
if(NOT NM)
  message(STATUS "${PROGRAM}: no nm found, one-definition check skipped")
  return()
endif()

# The first name a mangled symbol is scoped by ("run" in _Z3runIfEvv, "minnorm" in _ZN7minnorm3fooEv), or ""
# when the symbol is allowed without looking further (not mangled, std's abbreviations, operators).
function(first_scope symbol out)
  set(${out} "" PARENT_SCOPE)
  if(NOT symbol MATCHES "^_Z(.*)")
    return()
  endif()
  set(rest "${CMAKE_MATCH_1}")
  # Vtables, VTTs, type infos and their names, guard variables, reference temporaries, local entities (Z): the
  # entity they belong to comes next.
  while(rest MATCHES "^(T[VTIS]|G[VR]|Z)(.*)")
    set(rest "${CMAKE_MATCH_2}")
  endwhile()
  if(rest MATCHES "^N[rVK]*[RO]?(.*)")
    set(rest "${CMAKE_MATCH_1}")
  endif()
  if(rest MATCHES "^([0-9]+)(.*)")
    set(length ${CMAKE_MATCH_1})
    string(SUBSTRING "${CMAKE_MATCH_2}" 0 ${length} name)
    set(${out} "${name}" PARENT_SCOPE)
  endif()
endfunction()

set(objects "")
foreach(object ${OBJECTS})
  if(object MATCHES "_main\\.cpp\\.o$" OR NOT object MATCHES "\\.o(bj)?$")
    continue()  # the generated dispatcher defines only main; a precompiled header (.pch, .gch) is no object
  endif()
  list(APPEND objects ${object})
  execute_process(COMMAND ${NM} --defined-only -g ${object} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${NM} ${object} failed")
  endif()
  string(REGEX MATCHALL "[^\n]+" lines "${symbols}")
  foreach(line ${lines})
    if(NOT line MATCHES " [WVu] ([^ ]+)$")
      continue()
    endif()
    set(symbol ${CMAKE_MATCH_1})
    first_scope(${symbol} scope)
    if(scope STREQUAL "" OR scope IN_LIST NAMESPACES OR scope MATCHES "^(Eigen|__gnu_cxx|__cxxabiv1|bt.*)$")
      continue()
    endif()
    string(MAKE_C_IDENTIFIER "${symbol}" key)
    if(DEFINED seen_${key} AND NOT seen_${key} STREQUAL object)
      get_filename_component(a ${seen_${key}} NAME)
      get_filename_component(b ${object} NAME)
      string(APPEND clashes "  ${symbol} (${a} and ${b})\n")
    endif()
    set(seen_${key} ${object})
  endforeach()
endforeach()
if(clashes)
  file(REMOVE ${PROGRAM})
  message(FATAL_ERROR "${PROGRAM}: test files define the same name with external linkage; the linker keeps one "
          "copy for both, so make each file's helpers static or put them in an anonymous namespace "
          "(c++filt decodes the names):\n${clashes}")
endif()
