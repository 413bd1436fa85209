# no_outside_pointers.cmake can fail: on a small tree in WORKDIR with one planted pointer of each kind it must fail
# naming each plant's file:line (and not the fuzz corpus, whose contents are inputs), and on the same tree with the
# plants removed it must pass. The plants are spelled in pieces so that this file holds none of them.
# Usage: cmake -DWORKDIR=<scratch folder> -P no_outside_pointers_catches.cmake
cmake_policy(VERSION 3.20)
set(checker ${CMAKE_CURRENT_LIST_DIR}/no_outside_pointers.cmake)
set(notes "FAC")
string(APPEND notes "TS 2")
set(beside "..")
string(APPEND beside "/shared/notes.md")
set(tracker "Iss")
string(APPEND tracker "ue 14")
set(style "STY")
string(APPEND style "LE.md")

function(write_tree planted)
  file(REMOVE_RECURSE ${WORKDIR})
  file(WRITE ${WORKDIR}/README.md
       "# t\n\n## Installing\nSee [the results](docs/results.md) and [the web](https://example.org).\n")
  file(WRITE ${WORKDIR}/docs/results.md "# Results\n\n![figure](figures/a.svg)\n[back](../README.md#installing)\n")
  file(WRITE ${WORKDIR}/docs/figures/a.svg "<svg/>\n")
  file(WRITE ${WORKDIR}/tests/fuzz/corpus_x/input.txt "# as in ${notes}\n")
  file(WRITE ${WORKDIR}/src/ok.cpp "// How to install: README, \"Installing\"; the numbers in docs/results.md.\n")
  if(planted)
    file(WRITE ${WORKDIR}/include/a.hpp "#pragma once\n// the model of ${notes}\n")
    file(WRITE ${WORKDIR}/src/b.cpp "// see ${beside}\n")
    file(WRITE ${WORKDIR}/apps/c.cpp "// ${tracker}: exit codes\n\n// the ${style} habits\n")
    file(WRITE ${WORKDIR}/tests/d_test.cpp "// measured in docs/walks.md\n")
    file(APPEND ${WORKDIR}/docs/results.md "[gone](missing.md)\n")
    file(WRITE ${WORKDIR}/cmake/e.cmake "# defaults: README \"Why these defaults\"\n")
  endif()
endfunction()

write_tree(ON)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORKDIR} -P ${checker}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "with plants: exit ${rc}\n${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the checker passed a tree with planted pointers")
endif()
foreach(expected "include/a.hpp:2: points outside" "src/b.cpp:1: points outside" "apps/c.cpp:1: points outside"
                 "apps/c.cpp:3: points outside" "tests/d_test.cpp:1: 'docs/walks.md' does not exist"
                 "docs/results.md:5: link target 'missing.md' does not exist"
                 "cmake/e.cmake:1: README has no section 'Why these defaults'")
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the checker did not report '${expected}'")
  endif()
endforeach()
foreach(absent "corpus_x" "README.md:" "src/ok.cpp" "docs/results.md:3" "docs/results.md:4")
  string(FIND "${err}" "${absent}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the checker reported '${absent}', which is no pointer")
  endif()
endforeach()

write_tree(OFF)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORKDIR} -P ${checker}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the checker failed the tree without plants: exit ${rc}\n${err}")
endif()
file(REMOVE_RECURSE ${WORKDIR})
