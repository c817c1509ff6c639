teleop_add_test(test_measures EMBEDDED SOURCES
  activity_test.cpp
  measures_test.cpp
  fixed_point_test.cpp)
