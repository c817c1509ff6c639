teleop_add_test(test_hal_linux SOURCES
  udp_operator_link_test.cpp
  sodium_hmac_test.cpp)
