# Cross build for an aarch64 Linux computer (a humanoid's Jetson-class board) with Debian's
# g++-aarch64-linux-gnu. Tests run under qemu-aarch64 through ctest, which prepends
# CMAKE_CROSSCOMPILING_EMULATOR to every test command (gtest discovery included).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Libraries and binaries come from the target sysroot only; Eigen is header-only and
# architecture-independent, so its host headers are the target's too (hint below).
# Debian's multiarch packages (libsodium-dev:arm64, libbox2d-dev:arm64 for teleop_onboard)
# install into /usr/lib/aarch64-linux-gnu, found through CMAKE_LIBRARY_ARCHITECTURE.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen headers (architecture-independent)")

# -L tells qemu where the target's dynamic loader and libstdc++ live.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)

# GoogleTest is built from Debian's googletest sources with this toolchain (tests/).
set(TELEOP_GTEST_FROM_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources to cross-build")
