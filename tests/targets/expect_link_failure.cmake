# Passes when building TARGET in BUILD_DIR FAILS and the output contains EXPECT: a program
# that must not link (tests/targets/no_heap_probe.cpp) is rejected for the stated reason,
# not for an unrelated error.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} linked, but it references an allocator: the no-heap check is broken")
endif()
string(FIND "${out}${err}" "${EXPECT}" where)
if(where EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed to build, but not with \"${EXPECT}\":\n${out}${err}")
endif()
message(STATUS "${TARGET}: link rejected as expected (\"${EXPECT}\")")
