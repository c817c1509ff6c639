#pragma once
// The input format of the packet targets: one fuzz input is a stream of datagrams with their
// receive times, so a single input drives a receiver through a sequence (sessions, replays,
// reordering, ageing, a flood within one tick) instead of one packet. Each record is a 7-byte
// head and then the datagram:
//
//   byte 0      flags: bit 0 "forged", the mutator leaves this datagram's tag as it is;
//               bit 1 "hold", the receiver defers a due nonce rotation past this datagram
//   bytes 1-2   u16 LE: datagram length (cut to what is left of the input)
//   bytes 3-6   u32 LE: receive time advance since the previous datagram [us]
//
// A head cut short ends the stream; at most kMaxDatagrams are read. Read by the targets and
// the mutator, written by make_seeds.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/byte_codec.hpp"

namespace teleop::fuzz {

inline constexpr std::size_t kRecordHeadBytes = 7;
inline constexpr std::size_t kMaxDatagrams = 16;
inline constexpr std::uint8_t kRecordForged = 1U << 0;
inline constexpr std::uint8_t kRecordHold = 1U << 1;
/// Receive time before the first datagram's advance [ns].
inline constexpr std::uint64_t kStartRxNs = 1'000'000'000;
/// The receiver's tick [ns] (500 Hz): a new tick starts when rx / kTickNs changes.
inline constexpr std::uint64_t kTickNs = 2'000'000;

/// One datagram of the stream.
struct Record {
  std::size_t offset = 0;   ///< of its first byte in the input
  std::size_t size = 0;     ///< [bytes]
  std::uint64_t rx_ns = 0;  ///< receive time [ns, the receiver's monotonic clock]
  bool forged = false;
  bool hold = false;
};

struct Records {
  std::array<Record, kMaxDatagrams> at{};
  std::size_t count = 0;
};

/// Splits `in` into its records.
constexpr Records parse_records(std::span<const std::uint8_t> in) noexcept {
  Records out;
  std::size_t pos = 0;
  std::uint64_t rx_ns = kStartRxNs;
  while (out.count < kMaxDatagrams && in.size() - pos >= kRecordHeadBytes) {
    const std::uint8_t flags = protocol::get_u8(in, pos);
    const std::size_t want = protocol::get_u16(in, pos + 1);
    rx_ns += std::uint64_t{protocol::get_u32(in, pos + 3)} * 1000U;
    pos += kRecordHeadBytes;
    const std::size_t size = want < in.size() - pos ? want : in.size() - pos;
    out.at[out.count++] =
        Record{pos, size, rx_ns, (flags & kRecordForged) != 0, (flags & kRecordHold) != 0};
    pos += size;
  }
  return out;
}

}  // namespace teleop::fuzz
