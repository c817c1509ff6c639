# The target trace: the same fixed-point run on host x86, aarch64 (qemu-aarch64)
# and Cortex-M (qemu-system-arm), and the checks that the bare-metal link has no heap.
# tools/check-targets builds all three and compares their hashes.

if(NOT TELEOP_BARE_METAL)
  # Host and aarch64: the hash printer (tools/check-targets reads its line) and the tests.
  add_executable(trace_hash trace_hash_main.cpp)
  target_link_libraries(trace_hash PRIVATE teleop_firmware teleop_hal teleop_embedded_flags)
  teleop_add_test(test_targets EMBEDDED SOURCES trace_test.cpp)
  return()
endif()

# ---- Cortex-M images --------------------------------------------------------------------
find_program(QEMU_SYSTEM_ARM qemu-system-arm)
set(board_ld ${TELEOP_BOARD}.ld)
string(REPLACE "_" "-" qemu_machine ${TELEOP_BOARD})  # mps2_an386 -> mps2-an386

# teleop_bare_metal_image(<name> <sources...>): an ELF for TELEOP_BOARD with our startup and
# the board's linker script (which fails the link on any allocator reference).
function(teleop_bare_metal_image name)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/hal/bare_metal/startup.cpp)
  target_link_libraries(${name} PRIVATE teleop_firmware teleop_hal teleop_embedded_flags)
  target_compile_definitions(${name} PRIVATE TELEOP_BOARD_NAME="${qemu_machine}")
  target_link_options(${name} PRIVATE -L${PROJECT_SOURCE_DIR}/linker -T${board_ld}
                      -Wl,-Map=$<TARGET_FILE:${name}>.map -Wl,--print-memory-usage)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS
                        "${PROJECT_SOURCE_DIR}/linker/${board_ld};${PROJECT_SOURCE_DIR}/linker/cortex_m_sections.ld"
                        # ccache does not keep the -fcallgraph-info .ci files tools/stack-usage-elf reads.
                        CXX_COMPILER_LAUNCHER "")
endfunction()

teleop_bare_metal_image(trace_image trace_image_main.cpp)

# Programs that must not link; built only by their tests.
teleop_bare_metal_image(no_heap_probe no_heap_probe.cpp)
teleop_bare_metal_image(no_heap_new_probe no_heap_new_probe.cpp)
set_target_properties(no_heap_probe no_heap_new_probe PROPERTIES EXCLUDE_FROM_ALL ON)

add_test(NAME no_heap_link_fails_on_malloc
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=no_heap_probe
                 "-DEXPECT=no-heap image: malloc is referenced"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_link_failure.cmake)
add_test(NAME no_heap_link_fails_on_operator_new
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=no_heap_new_probe
                 "-DEXPECT=operator new"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_link_failure.cmake)
set_tests_properties(no_heap_link_fails_on_malloc no_heap_link_fails_on_operator_new
                     PROPERTIES TIMEOUT 120 RUN_SERIAL ON)

# The image itself, under QEMU with instruction counting; passes when it exits 0 and
# prints its hash line (and, with -DTELEOP_EXPECTED_TRACE_HASH=0x..., when that matches).
if(QEMU_SYSTEM_ARM)
  add_test(NAME trace_image_runs_under_qemu
           COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DMACHINE=${qemu_machine}
                   -DIMAGE=$<TARGET_FILE:trace_image> -DEXPECTED_HASH=${TELEOP_EXPECTED_TRACE_HASH}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_image.cmake)
  set_tests_properties(trace_image_runs_under_qemu PROPERTIES TIMEOUT 120)
endif()

# No software double arithmetic reachable from Core::step (the M3 has no FPU: every
# run-time Fixed(double) is a libgcc call; constants are converted at construction). Walks
# the image's direct call graph from its disassembly (soft_double_reach.py, docs/targets.md).
find_program(PYTHON3_FOR_TESTS python3)
if(PYTHON3_FOR_TESTS AND CMAKE_OBJDUMP)
  add_test(NAME no_soft_double_reachable_from_step
           COMMAND ${PYTHON3_FOR_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/soft_double_reach.py
                   --elf $<TARGET_FILE:trace_image> --objdump ${CMAKE_OBJDUMP})
  set_tests_properties(no_soft_double_reachable_from_step PROPERTIES TIMEOUT 60)
endif()
