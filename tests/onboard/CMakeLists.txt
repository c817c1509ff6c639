# The onboard program and tools/send: their parts and the link end to end (in process, real
# sockets on 127.0.0.1, simulated clock; also under qemu in the aarch64 build), the link under
# every injected fault, and the programs end to end (native builds).
if(TARGET teleop_onboard_lib)
  teleop_add_test(test_onboard SOURCES
    onboard_parts_test.cpp
    bus_robot_test.cpp
    link_lossless_test.cpp
    LIBS teleop_onboard_lib)
  if(CMAKE_CROSSCOMPILING)
    target_compile_definitions(test_onboard PRIVATE TELEOP_TESTS_UNDER_EMULATION=1)
  endif()
  if(NOT CMAKE_CROSSCOMPILING)
    teleop_add_test(test_onboard_faults SOURCES
      link_faults_test.cpp
      LIBS teleop_onboard_lib)
    # The operator page's server against a libwebsockets TLS client on 127.0.0.1.
    teleop_add_test(test_onboard_page SOURCES
      operator_page_server_test.cpp
      LIBS teleop_onboard_lib ${LWS_LIBRARY})
    target_include_directories(test_onboard_page SYSTEM PRIVATE ${LWS_INCLUDE_DIR})
    target_compile_definitions(test_onboard_page PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  if(TARGET teleop_host_sim)
    teleop_add_test(test_onboard_programs TIMEOUT 300 SOURCES
      onboard_program_test.cpp
      ../host_sim/render_caches_env.cpp
      LIBS teleop_onboard_lib teleop_host_sim)
    target_compile_definitions(test_onboard_programs PRIVATE
      TELEOP_ONBOARD_EXE="$<TARGET_FILE:teleop_onboard>")
    add_dependencies(test_onboard_programs teleop_onboard)
    # The four-process chain over Cyclone DDS on loopback (its own domain ids, 90-99).
    teleop_add_test(test_onboard_dds TIMEOUT 300 SOURCES
      onboard_dds_program_test.cpp
      ../host_sim/render_caches_env.cpp
      LIBS teleop_onboard_lib teleop_host_sim)
    target_compile_definitions(test_onboard_dds PRIVATE
      TELEOP_ONBOARD_EXE="$<TARGET_FILE:teleop_onboard>"
      TELEOP_HOST_SIM_EXE="$<TARGET_FILE:host_sim>")
    add_dependencies(test_onboard_dds teleop_onboard host_sim)
  endif()
endif()
