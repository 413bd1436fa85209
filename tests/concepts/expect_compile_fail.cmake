# Compiles SOURCE as it is (must succeed) and with -DMISSING_MEMBER (must fail with CONCEPT in the compiler's
# message): a type that misses a member is refused at the template's door, by the concept's name, not deep inside
# the template.
foreach(mode ok fail)
  set(defs "")
  if(mode STREQUAL "fail")
    set(defs -DMISSING_MEMBER)
  endif()
  execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only ${defs} -I${INCLUDE} -isystem ${EIGEN} ${SOURCE}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(mode STREQUAL "ok" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "the conforming type of ${SOURCE} does not compile:\n${err}")
  endif()
  if(mode STREQUAL "fail")
    if(rc EQUAL 0)
      message(FATAL_ERROR "${SOURCE} compiled with MISSING_MEMBER, but its type then misses a member ${CONCEPT} requires")
    endif()
    string(FIND "${err}" "${CONCEPT}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the compiler refused ${SOURCE} with MISSING_MEMBER without naming ${CONCEPT}:\n${err}")
    endif()
  endif()
endforeach()
message(STATUS "refused by ${CONCEPT}, as it must be")
