teleop_add_test(test_control EMBEDDED SOURCES
  activity_test.cpp
  param_table_test.cpp
  concepts_test.cpp
  input_mapping_test.cpp
  head_test.cpp
  arm_test.cpp
  arm_schedule_test.cpp
  fast_hand_test.cpp
  torso_base_test.cpp
  device_assist_test.cpp
  safety_test.cpp
  safety_governor_test.cpp
  golden_test.cpp
  property_test.cpp
  # The blocks on their own, without a Core.
  blocks/head_controller_test.cpp
  blocks/clutch_test.cpp
  blocks/arm_ik_schedule_test.cpp
  blocks/arm_ik_schedule_sliced_test.cpp
  blocks/arm_ik_schedule_tiago_test.cpp
  blocks/arm_ik_schedule_catch_up_test.cpp
  blocks/arm_homing_test.cpp
  blocks/torso_controller_test.cpp
  blocks/base_controller_test.cpp
  blocks/pad_mapping_test.cpp
  blocks/tracking_monitor_test.cpp
  blocks/link_watchdog_test.cpp
  blocks/estop_test.cpp
  blocks/guard_cone_test.cpp
  blocks/lidar_guard_test.cpp
  blocks/hand_speed_test.cpp
  blocks/countdown_test.cpp)
target_compile_definitions(test_control PRIVATE
  TELEOP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden" TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Replaces the global allocation functions: its own executable, so nothing else is affected.
teleop_add_test(test_control_noheap EMBEDDED SOURCES no_heap_test.cpp)

# The golden trace's generator: run only by tools/regen-golden.
add_executable(control_golden_gen golden_gen.cpp)
target_link_libraries(control_golden_gen PRIVATE teleop_firmware teleop_hal)
