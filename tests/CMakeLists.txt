if(TELEOP_GTEST_FROM_SOURCE)
  include(${PROJECT_SOURCE_DIR}/cmake/gtest_from_source.cmake)  # cross builds (aarch64)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# teleop_add_test(<name> SOURCES <files...> [LIBS <libs...>] [EMBEDDED])
# One executable per area keeps the build lean on two cores; EMBEDDED compiles it with the
# firmware's own rules (no exceptions, no RTTI) so the core is tested as it ships.
function(teleop_add_test name)
  cmake_parse_arguments(T "EMBEDDED" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE teleop_firmware teleop_hal GTest::gtest GTest::gtest_main ${T_LIBS})
  if(T_EMBEDDED)
    target_link_libraries(${name} PRIVATE teleop_embedded_flags)
    target_compile_definitions(${name} PRIVATE GTEST_HAS_EXCEPTIONS=0 GTEST_HAS_RTTI=0)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

# Each area owns its own folder and CMakeLists.txt.
set(teleop_test_areas math kinematics fixed_point control measures protocol hal host_sim study onboard dds targets layers)
if(CMAKE_CROSSCOMPILING)
  # Cross builds test the firmware, the Linux link and the onboard program (with the
  # simulated robot: Box2D and libsodium from Debian's arm64 packages), and the target trace.
  set(teleop_test_areas math kinematics fixed_point control measures protocol hal onboard targets)
endif()
foreach(area ${teleop_test_areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The operator's web page, in node and in a real browser against teleop_onboard (native
# builds: the browser and the page server are the host's).
if(TARGET teleop_onboard AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(operator)
endif()
