teleop_add_test(test_measures EMBEDDED SOURCES
  measures_test.cpp
  fixed_point_test.cpp)
