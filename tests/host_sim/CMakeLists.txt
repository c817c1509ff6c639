# host_sim: the plant, the object rules, the CLI and CSV parsing (fast), then every scene with
# every scripted operator and the determinism of the logs (slower, one test per run so that
# ctest spreads them over the cores).
teleop_add_test(test_host_sim SOURCES
  world_test.cpp
  objects_test.cpp
  cli_test.cpp
  params_cli_test.cpp
  csv_operator_test.cpp
  csv_operator_validation_test.cpp
  recorded_operator_test.cpp
  output_errors_test.cpp
  render_caches_env.cpp
  guard_test.cpp
  gui_events_test.cpp
  video_writer_test.cpp
  population_test.cpp
  LIBS teleop_host_sim)
target_compile_definitions(test_host_sim PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
teleop_add_test(test_host_sim_scenes TIMEOUT 900 SOURCES
  scenes_test.cpp
  fast_swing_test.cpp
  determinism_test.cpp
  render_caches_env.cpp
  LIBS teleop_host_sim)

# The real executable on a bad argument: one line on stderr, exit code 2.
add_test(NAME host_sim_exe_bad_argument COMMAND host_sim --no-such-flag)
set_tests_properties(host_sim_exe_bad_argument PROPERTIES WILL_FAIL TRUE)
add_test(NAME host_sim_exe_help COMMAND host_sim --help)
set_tests_properties(host_sim_exe_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: host_sim")
# The real executable writing all four outputs, pictures included, exits 0: under the
# sanitizer preset this is also the leak check of cairo's text through fontconfig.
add_test(NAME host_sim_exe_writes_pictures
         COMMAND host_sim --scene unimanual_translation --seconds 0.5
                 --out ${CMAKE_CURRENT_BINARY_DIR}/host_sim_exe_pictures)
# The real executable completing a scene on the G1 profile, in G1's own layout (~0.3 s).
add_test(NAME host_sim_exe_g1_completes_a_scene
         COMMAND host_sim --profile g1 --scene unimanual_translation
                 --out ${CMAKE_CURRENT_BINARY_DIR}/host_sim_exe_g1)
set_tests_properties(host_sim_exe_g1_completes_a_scene PROPERTIES
                     PASS_REGULAR_EXPRESSION "success +yes")
