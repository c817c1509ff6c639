# Cortex-M3 (no FPU: float in software, fixed point in integers) on QEMU's mps2-an385 board.
set(TELEOP_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(TELEOP_BOARD mps2_an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
