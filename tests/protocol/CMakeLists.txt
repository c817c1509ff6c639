# Everything that signs or checks a packet uses libsodium's HMAC (hal/linux/sodium_hmac.hpp),
# on every Linux build (the aarch64 one with Debian's libsodium-dev:arm64).
teleop_add_test(test_protocol EMBEDDED SOURCES
  replay_window_test.cpp
  freshness_test.cpp
  operator_input_packet_test.cpp
  status_packet_test.cpp
  operator_link_guard_test.cpp
  guard_attack_test.cpp
  operator_sender_test.cpp
  protocol_doc_test.cpp
  shared_vectors_test.cpp
  fuzz_test.cpp)
# The byte-exact example packet lives in the doc, and the vectors shared with the operator's
# page (tools/operator/test) in vectors/; the tests read both from the source tree.
target_compile_definitions(test_protocol PRIVATE
  TELEOP_PROTOCOL_DOC="${PROJECT_SOURCE_DIR}/docs/protocol.md"
  TELEOP_PROTOCOL_VECTORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/vectors")
