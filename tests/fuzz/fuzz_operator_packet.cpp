// The operator-input decoder on any bytes: it never crashes or trips a sanitizer, and a
// datagram it accepts is the one encode() writes for the decoded value (no two datagrams
// mean the same input, nothing is silently dropped).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "firmware/protocol/operator_input_packet.hpp"
#include "tests/fuzz/frame_mutator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace p = teleop::protocol;
  const auto r = p::decode_operator_input<double>(std::span<const std::uint8_t>(data, size));
  if (r.ok()) {
    std::array<std::uint8_t, p::kOperatorInputBytes> out{};
    const p::EncodeResult e = p::encode(r.value, out);
    if (e.status != p::ProtocolStatus::kOk || e.size != size ||
        !std::equal(out.begin(), out.end(), data)) {
      std::abort();
    }
  }
  return 0;
}
