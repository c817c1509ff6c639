# libFuzzer targets, built by the fuzz preset only (TELEOP_BUILD_FUZZ; docs/testing.md).
# Each target is instrumented for coverage and built with ASan + UBSan, every UBSan report
# fatal; tools/fuzz runs each on a copy of corpus/<target>/ with the MAX_LEN given here.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TELEOP_BUILD_FUZZ needs clang's libFuzzer: configure with --preset fuzz")
endif()
find_path(BOX2D_INCLUDE_DIR box2d/box2d.h REQUIRED)  # host_sim/operator.hpp's includes

set(teleop_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
set(teleop_fuzz_list "")

# teleop_add_fuzzer(<name> MAX_LEN <bytes> SOURCES <files...>)
function(teleop_add_fuzzer name)
  cmake_parse_arguments(F "" "MAX_LEN" "SOURCES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE ${teleop_fuzz_flags})
  target_link_options(${name} PRIVATE ${teleop_fuzz_flags})
  target_link_libraries(${name} PRIVATE teleop_firmware teleop_hal)
  target_include_directories(${name} SYSTEM PRIVATE ${BOX2D_INCLUDE_DIR})
  # Replays the committed seeds once (no fuzzing, the tree is not written): ctest --preset fuzz.
  file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  add_test(NAME Fuzz.${name}.Seeds COMMAND ${name} ${seeds})
  set(teleop_fuzz_list "${teleop_fuzz_list}${name} ${F_MAX_LEN}\n" PARENT_SCOPE)
endfunction()

# Text inputs get room for several lines past the seeds. A packet input is a stream of
# datagrams (datagram_stream.hpp): room for about 10 operator packets or 7 statuses, each
# record free to be truncated or over-long.
teleop_add_fuzzer(fuzz_param_text MAX_LEN 1024 SOURCES fuzz_param_text.cpp)
teleop_add_fuzzer(fuzz_operator_csv MAX_LEN 4096 SOURCES
  fuzz_operator_csv.cpp ${PROJECT_SOURCE_DIR}/host_sim/csv_operator.cpp)
teleop_add_fuzzer(fuzz_operator_packet MAX_LEN 2048 SOURCES fuzz_operator_packet.cpp)
teleop_add_fuzzer(fuzz_status_packet MAX_LEN 5120 SOURCES fuzz_status_packet.cpp)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt "${teleop_fuzz_list}")

# Writes the packet-stream and CSV seeds: make_fuzz_seeds tests/fuzz/corpus
add_executable(make_fuzz_seeds make_seeds.cpp ${PROJECT_SOURCE_DIR}/host_sim/csv_operator.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE teleop_firmware teleop_hal)
target_include_directories(make_fuzz_seeds SYSTEM PRIVATE ${BOX2D_INCLUDE_DIR})

# Replays each committed packet seed and compares its verdicts with the scenario it was
# written for: ctest --preset fuzz (Fuzz.SeedVerdicts).
add_executable(fuzz_seed_verdicts seed_verdicts.cpp)
target_link_libraries(fuzz_seed_verdicts PRIVATE teleop_firmware teleop_hal)
add_test(NAME Fuzz.SeedVerdicts COMMAND fuzz_seed_verdicts ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
