# GoogleTest built with the current (cross) toolchain from Debian's googletest sources,
# for targets whose sysroot has no prebuilt libgtest (aarch64). Provides the same
# GTest::gtest and GTest::gtest_main targets as find_package(GTest), so test
# CMakeLists.txt files are the same for host and cross builds.
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(gtest_disable_pthreads OFF CACHE BOOL "" FORCE)
add_subdirectory(${TELEOP_GTEST_FROM_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
if(NOT TARGET GTest::gtest)
  add_library(GTest::gtest ALIAS gtest)
  add_library(GTest::gtest_main ALIAS gtest_main)
endif()
