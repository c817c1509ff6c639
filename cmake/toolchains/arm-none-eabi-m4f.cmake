# Cortex-M4F (single-precision FPU, hard-float ABI) on QEMU's mps2-an386 board.
set(TELEOP_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(TELEOP_BOARD mps2_an386)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
