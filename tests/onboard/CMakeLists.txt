# The onboard program and tools/send: their parts, the link under injected faults (in
# process, real sockets on 127.0.0.1, simulated clock), and the programs end to end.
if(TARGET teleop_onboard_lib)
  teleop_add_test(test_onboard SOURCES
    onboard_parts_test.cpp
    link_faults_test.cpp
    ../host_sim/lsan_suppressions.cpp
    LIBS teleop_onboard_lib)
  teleop_add_test(test_onboard_programs TIMEOUT 300 SOURCES
    onboard_program_test.cpp
    ../host_sim/lsan_suppressions.cpp
    LIBS teleop_onboard_lib teleop_host_sim)
  target_compile_definitions(test_onboard_programs PRIVATE
    TELEOP_ONBOARD_EXE="$<TARGET_FILE:teleop_onboard>")
  add_dependencies(test_onboard_programs teleop_onboard)
endif()
