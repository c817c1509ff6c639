# Shared part of the bare-metal Cortex-M toolchains (Debian gcc-arm-none-eabi with newlib's
# headers and libc/libm; libstdc++ is used for its headers only). Included by the per-core
# files, which set TELEOP_CPU_FLAGS and TELEOP_BOARD first.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# The compiler checks cannot link a program without our startup file and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Eigen is header-only and architecture-independent; a Generic system has no default
# search prefixes, so name it.
set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen headers (architecture-independent)")
set(TELEOP_BARE_METAL ON CACHE BOOL "Cross build for a bare-metal Cortex-M target" FORCE)
set(TELEOP_BOARD ${TELEOP_BOARD} CACHE STRING "QEMU board the image and linker script are for")

# Why each flag:
#  -ffunction-sections/-fdata-sections + --gc-sections: unused template instantiations go.
#  -fno-threadsafe-statics: one thread, and no __cxa_guard_* from libsupc++.
#  -fno-use-cxa-atexit: no destructor registration (an image never returns from main).
#  -Wno-psabi: silences GCC's note that passing a small trivial class (math::Fixed) in a
#   register changed in GCC 7.1; every object here is built by the one compiler.
#  -fstack-usage -fcallgraph-info=su: per-function stack and the call graph for
#   tools/stack-usage (one .su and one .ci beside every object file).
set(CMAKE_C_FLAGS_INIT "${TELEOP_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${TELEOP_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -Wno-psabi -fstack-usage -fcallgraph-info=su")
# -nostartfiles: our own startup (hal/bare_metal/startup.cpp) replaces crt0, whose
# _start would pull in newlib's atexit machinery. -nostdlib: only what we name is linked
# (libc for memcpy/memset, libm for float math, libgcc for soft-float and division), so
# libstdc++/libsupc++ (operator new) can never sneak in.
# Release at -O2, not -O3: -O3 roughly doubles the image (121 KiB of the 128 KiB budget vs
# 60 KiB) for about 20% fewer instructions per tick (docs/targets.md has both).
# (A cache entry: CMake appends its own -O3 to the _INIT variable, and the last -O wins.)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags for the Cortex-M images")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${TELEOP_CPU_FLAGS} -nostartfiles -nostdlib -Wl,--gc-sections")
set(CMAKE_CXX_STANDARD_LIBRARIES "-Wl,--start-group -lc -lm -lgcc -Wl,--end-group")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
