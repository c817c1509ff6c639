teleop_add_test(test_hal_linux SOURCES
  operator_link_test.cpp
  page_port_test.cpp
  camera_frame_test.cpp
  sodium_hmac_test.cpp
  key_file_test.cpp)
if(CMAKE_CROSSCOMPILING)
  target_compile_definitions(test_hal_linux PRIVATE TELEOP_TESTS_UNDER_EMULATION=1)
endif()

# tools/keygen end to end, its key read back by the loader the robot runs (native builds:
# the script runs the checker directly).
if(CMAKE_CROSSCOMPILING)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(key_file_check key_file_check.cpp)
target_link_libraries(key_file_check PRIVATE teleop_hal)
add_test(NAME Keygen.KeyIsLoadableOwnerOnlyAndNeverOverwritten
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/keygen_test.py
                 ${PROJECT_SOURCE_DIR}/tools/keygen $<TARGET_FILE:key_file_check>)
add_test(NAME Keygen.TlsCertificateAndQrCode
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/keygen_tls_test.py
                 ${PROJECT_SOURCE_DIR}/tools/keygen)
