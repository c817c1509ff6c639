teleop_add_test(test_math EMBEDDED SOURCES
  rotation_test.cpp
  subproblems_test.cpp
  linalg_test.cpp)
