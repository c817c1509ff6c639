# One executable for every IK benchmark. KDL (Debian liborocos-kdl-dev) is a benchmark-only
# dependency: the KDL comparison joins when it is found. Optional sources (another
# engineer's) join when present.
set(_ik_benches bench_ik_srs_g1.cpp bench_ik_tiago.cpp)
set(_present)
foreach(src ${_ik_benches})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    list(APPEND _present ${src})
  endif()
endforeach()
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  list(APPEND _present bench_kdl.cpp)
endif()
teleop_add_bench(bench_ik SOURCES ${_present})
if(orocos_kdl_FOUND)
  target_include_directories(bench_ik SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_ik PRIVATE ${orocos_kdl_LIBRARIES})
endif()
# The hard IK target families (tests/kinematics/hard_targets.hpp), a separate executable so
# that it builds and runs on its own.
teleop_add_bench(bench_ik_hard SOURCES bench_ik_hard.cpp)
