# Runs a Cortex-M image under qemu-system-arm with semihosting and instruction counting.
# Passes when the image exits 0 and prints its trace_hash line (QEMU writes semihosting
# output to its stderr when no chardev is given); when EXPECTED_HASH is set,
# the printed hash must equal it. -icount shift=0: 1 ns of virtual time per instruction,
# which makes the image's SysTick figures instruction counts (docs/targets.md).
execute_process(
  COMMAND timeout 60 ${QEMU} -M ${MACHINE} -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -icount shift=0 -kernel ${IMAGE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "image exited with ${rc}")
endif()
string(REGEX MATCH "trace_hash=(0x[0-9a-f]+)" line "${out}${err}")
if(NOT line)
  message(FATAL_ERROR "no trace_hash line in the image's output")
endif()
if(EXPECTED_HASH AND NOT CMAKE_MATCH_1 STREQUAL EXPECTED_HASH)
  message(FATAL_ERROR "trace hash ${CMAKE_MATCH_1} differs from the expected ${EXPECTED_HASH}")
endif()
