# The core is header-only templates on the scalar type: every target instantiates what it uses.
add_library(teleop_firmware INTERFACE)
target_include_directories(teleop_firmware INTERFACE ${PROJECT_SOURCE_DIR})
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
# Eigen is a system header: its own warnings are not ours. EIGEN_NO_MALLOC turns any hidden
# dynamic allocation inside Eigen into an assertion.
target_include_directories(teleop_firmware SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})
target_compile_definitions(teleop_firmware INTERFACE EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
target_link_libraries(teleop_firmware INTERFACE teleop_warnings)
