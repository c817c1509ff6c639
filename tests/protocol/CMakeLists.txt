teleop_add_test(test_protocol EMBEDDED SOURCES
  crc32_test.cpp
  operator_input_packet_test.cpp
  status_packet_test.cpp
  sequence_filter_test.cpp
  fuzz_test.cpp)
