#pragma once
// Builds the packet seeds of make_seeds: a stream of datagrams in the format of
// datagram_stream.hpp, and authentic v2 packets under the fuzz key (fuzz_link.hpp) to put in
// it. The sender's clock is the receiver's plus kSenderClockOffsetNs, so a packet stamped
// "now" arrives with no delay and a packet stamped earlier arrives late by that much.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/packet.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "tests/fuzz/datagram_stream.hpp"
#include "tests/fuzz/fuzz_link.hpp"

namespace teleop::fuzz {

using Bytes = std::vector<std::uint8_t>;

/// The sender's clock minus the receiver's [ns]: the link needs no synchronised clocks.
inline constexpr std::uint64_t kSenderClockOffsetNs = 987'654'321'000ULL;

class SeedStream {
 public:
  /// Moves the receive time on by `us` [us]: the next datagram's advance.
  SeedStream& wait_us(std::uint32_t us) {
    pending_us_ += us;
    rx_ns_ += std::uint64_t{us} * 1000U;
    return *this;
  }
  /// The receive time of the next datagram [ns].
  std::uint64_t rx_ns() const { return rx_ns_; }
  /// The sender's clock when the next datagram is received [ns].
  std::uint64_t sender_ns() const { return rx_ns_ + kSenderClockOffsetNs; }

  /// Appends one record: `flags` (kRecordForged, kRecordHold) and the datagram.
  SeedStream& add(const Bytes& d, std::uint8_t flags = 0) {
    std::array<std::uint8_t, kRecordHeadBytes> head{};
    protocol::put_u8(head, 0, flags);
    protocol::put_u16(head, 1, static_cast<std::uint16_t>(d.size()));
    protocol::put_u32(head, 3, pending_us_);
    bytes_.insert(bytes_.end(), head.begin(), head.end());
    bytes_.insert(bytes_.end(), d.begin(), d.end());
    pending_us_ = 0;
    return *this;
  }

  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
  std::uint64_t rx_ns_ = kStartRxNs;
  std::uint32_t pending_us_ = 0;
};

/// An authentic operator packet (empty when `in` cannot be encoded).
inline Bytes operator_packet(const protocol::Header& h, const io::OperatorInput<double>& in) {
  Bytes b(protocol::kOperatorInputBytes);
  const auto r = protocol::encode_operator_input(in, h, fuzz_auth(), std::span<std::uint8_t>(b));
  return r.status == protocol::ProtocolStatus::kOk ? b : Bytes{};
}

/// An authentic status packet (empty when `s` cannot be encoded).
inline Bytes status_packet(const protocol::Header& h, const io::Status<double>& s) {
  Bytes b(protocol::kStatusBytes);
  const auto r = protocol::encode_status(s, h, fuzz_auth(), std::span<std::uint8_t>(b));
  return r.status == protocol::ProtocolStatus::kOk ? b : Bytes{};
}

/// `b` with its tag bytes flipped: what a forger without the key sends.
inline Bytes forged(Bytes b) {
  for (std::size_t i = b.size() - protocol::kTagBytes; i < b.size(); ++i) {
    b[i] = static_cast<std::uint8_t>(b[i] ^ 0x5AU);
  }
  return b;
}

/// `b` tagged again after a deliberate edit (as only a key holder could).
inline Bytes retagged(Bytes b) {
  const std::span<std::uint8_t> s(b);
  fuzz_auth().tag(s.first(s.size() - protocol::kTagBytes), s.last<protocol::kTagBytes>());
  return b;
}

}  // namespace teleop::fuzz
