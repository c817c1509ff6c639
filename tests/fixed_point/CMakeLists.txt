teleop_add_test(test_fixed_point EMBEDDED SOURCES
  fixed_arithmetic_test.cpp
  fixed_math_test.cpp
  fixed_eigen_test.cpp
  fixed_generic_test.cpp
  fixed_selftest_test.cpp
  fixed_ik_loop_test.cpp
  fixed_sparse_paths_test.cpp)
