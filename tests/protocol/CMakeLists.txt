# The window and the freshness estimate need no crypto; everything that signs or checks a
# packet uses libsodium's HMAC (hal/linux/sodium_hmac.hpp), native builds only.
set(protocol_sources replay_window_test.cpp freshness_test.cpp)
if(SODIUM_LIBRARY)
  list(APPEND protocol_sources
    operator_input_packet_test.cpp
    status_packet_test.cpp
    operator_link_guard_test.cpp
    guard_attack_test.cpp
    operator_sender_test.cpp
    protocol_doc_test.cpp
    fuzz_test.cpp)
endif()
teleop_add_test(test_protocol EMBEDDED SOURCES ${protocol_sources})
# The byte-exact example packet lives in the doc; the test reads it from there.
target_compile_definitions(test_protocol PRIVATE
  TELEOP_PROTOCOL_DOC="${PROJECT_SOURCE_DIR}/docs/protocol.md")
