# The core is header-only templates on the scalar type: every target instantiates what it
# uses. One INTERFACE target per module (teleop_math, teleop_io, ...), each linking the
# modules cmake/layers.txt lets it include; tools/check-layers enforces the same table on the
# include lines. teleop_firmware is all of them.
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)

file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/layers.txt teleop_layer_lines)
set(teleop_firmware_modules "")
foreach(line IN LISTS teleop_layer_lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(POP_FRONT fields module folder)
  if(NOT folder MATCHES "^firmware/")
    continue()
  endif()
  add_library(teleop_${module} INTERFACE)
  target_include_directories(teleop_${module} INTERFACE ${PROJECT_SOURCE_DIR})
  foreach(dep IN LISTS fields)
    target_link_libraries(teleop_${module} INTERFACE teleop_${dep})
  endforeach()
  list(APPEND teleop_firmware_modules teleop_${module})
endforeach()

# Eigen is a system header: its own warnings are not ours. EIGEN_NO_MALLOC turns any hidden
# dynamic allocation inside Eigen into an assertion.
target_include_directories(teleop_math SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})
target_compile_definitions(teleop_math INTERFACE EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
target_link_libraries(teleop_math INTERFACE teleop_warnings)

add_library(teleop_firmware INTERFACE)
target_link_libraries(teleop_firmware INTERFACE ${teleop_firmware_modules})
