#pragma once
// What both packets of the onboard link share (version 2): the 40-byte authenticated header
// (magic, version, flags, length, session, counter, timestamp, peer), the 16-byte tag that
// ends every packet, the frame checks and the float wire conversions. Layouts:
// docs/protocol.md.
//
// The header is covered by the tag like the payload, so nothing in it can be changed in
// transit; the frame checks here only reject what is cheaply recognised as not ours before
// any tag is computed.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "firmware/math/scalar.hpp"
#include "firmware/protocol/byte_codec.hpp"

namespace teleop::protocol {

/// Outcome of an encode or of the frame check.
enum class ProtocolStatus : std::uint8_t {
  kOk = 0,
  kTooShort = 1,    ///< buffer smaller than the packet (encode) or than a header + tag
  kBadMagic = 2,    ///< not this packet type
  kBadLength = 3,   ///< length field differs from the datagram size or the layout's size
  kBadVersion = 4,  ///< a layout version this build does not speak
  kBadValue = 5,    ///< a field is NaN/Inf, out of its range, or a reserved bit is set
};

/// A short name for logs ("ok", "too_short", ...).
constexpr const char* to_string(ProtocolStatus s) noexcept {
  switch (s) {
    case ProtocolStatus::kOk:
      return "ok";
    case ProtocolStatus::kTooShort:
      return "too_short";
    case ProtocolStatus::kBadMagic:
      return "bad_magic";
    case ProtocolStatus::kBadLength:
      return "bad_length";
    case ProtocolStatus::kBadVersion:
      return "bad_version";
    case ProtocolStatus::kBadValue:
      return "bad_value";
  }
  return "unknown";
}

/// Result of an encode: the bytes written when status is kOk, else 0.
struct EncodeResult {
  ProtocolStatus status = ProtocolStatus::kOk;
  std::size_t size = 0;  ///< [bytes]
};

inline constexpr std::uint8_t kProtocolVersion = 2;
inline constexpr std::size_t kHeaderBytes = 40;
/// HMAC-SHA-256 truncated to 128 bits (docs/decisions.md).
inline constexpr std::size_t kTagBytes = 16;

/// Header field offsets [bytes].
inline constexpr std::size_t kOffMagic = 0;
inline constexpr std::size_t kOffVersion = 4;
inline constexpr std::size_t kOffFlags = 5;
inline constexpr std::size_t kOffLength = 6;
inline constexpr std::size_t kOffSession = 8;
inline constexpr std::size_t kOffCounter = 16;
inline constexpr std::size_t kOffTimestamp = 24;
inline constexpr std::size_t kOffPeer = 32;

/// The header's variable fields (magic, version and length follow from the packet type).
struct Header {
  std::uint8_t flags = 0;
  std::uint64_t session_id = 0;    ///< the sender's random session id, never 0
  std::uint64_t counter = 0;       ///< per session: 1, 2, 3, ...
  std::uint64_t timestamp_ns = 0;  ///< the sender's monotonic clock [ns]
  /// Operator packets: the robot nonce they are bound to (0 before it is known). Status
  /// packets: the operator session the robot answers (0 if none).
  std::uint64_t peer = 0;
};

/// Four ASCII bytes as the little-endian u32 they are on the wire.
constexpr std::uint32_t magic(char a, char b, char c, char d) noexcept {
  return static_cast<std::uint32_t>(static_cast<std::uint8_t>(a)) |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(d)) << 24;
}

/// Writes the header of a `size`-byte packet (size includes header and tag).
constexpr void put_header(std::span<std::uint8_t> b, std::uint32_t packet_magic, std::size_t size,
                          const Header& h) noexcept {
  put_u32(b, kOffMagic, packet_magic);
  put_u8(b, kOffVersion, kProtocolVersion);
  put_u8(b, kOffFlags, h.flags);
  put_u16(b, kOffLength, static_cast<std::uint16_t>(size));
  put_u64(b, kOffSession, h.session_id);
  put_u64(b, kOffCounter, h.counter);
  put_u64(b, kOffTimestamp, h.timestamp_ns);
  put_u64(b, kOffPeer, h.peer);
}

/// Reads the variable header fields. Call only on a buffer of at least kHeaderBytes.
constexpr Header get_header(std::span<const std::uint8_t> b) noexcept {
  return Header{get_u8(b, kOffFlags), get_u64(b, kOffSession), get_u64(b, kOffCounter),
                get_u64(b, kOffTimestamp), get_u64(b, kOffPeer)};
}

/// The checks before any tag is computed, in this order: at least a header and a tag
/// (kTooShort), the magic (kBadMagic), the length field equal to both the datagram size and
/// the layout's `size` (kBadLength), the version (kBadVersion).
constexpr ProtocolStatus check_frame(std::span<const std::uint8_t> b, std::uint32_t packet_magic,
                                     std::size_t size) noexcept {
  if (b.size() < kHeaderBytes + kTagBytes) {
    return ProtocolStatus::kTooShort;
  }
  if (get_u32(b, kOffMagic) != packet_magic) {
    return ProtocolStatus::kBadMagic;
  }
  const std::uint16_t length = get_u16(b, kOffLength);
  if (length != b.size() || length != size) {
    return ProtocolStatus::kBadLength;
  }
  if (get_u8(b, kOffVersion) != kProtocolVersion) {
    return ProtocolStatus::kBadVersion;
  }
  return ProtocolStatus::kOk;
}

/// The bytes a tag covers: everything before the last kTagBytes. `b` holds one whole packet.
constexpr std::span<const std::uint8_t> tagged_part(std::span<const std::uint8_t> b) noexcept {
  return b.first(b.size() - kTagBytes);
}

/// The tag: the last kTagBytes of one whole packet.
constexpr std::span<const std::uint8_t, kTagBytes> tag_part(
    std::span<const std::uint8_t> b) noexcept {
  return b.last<kTagBytes>();
}

/// True when `v` is finite and within [lo, hi]. On the float wire value, before conversion
/// into the core's scalar, so a fixed-point core never sees a value it cannot hold.
inline bool in_range(float v, float lo, float hi) noexcept {
  return math::isfinite(v) && v >= lo && v <= hi;
}

/// A core scalar as the binary32 the wire carries (rounds a double to nearest). A value
/// beyond float's range (or NaN) becomes NaN, which in_range() rejects: narrowing it
/// directly would be undefined behaviour.
template <class S>
float wire(S v) noexcept {
  const double d = math::to_double(v);
  constexpr double kMax = static_cast<double>(std::numeric_limits<float>::max());
  return d >= -kMax && d <= kMax ? static_cast<float>(d) : std::numeric_limits<float>::quiet_NaN();
}

/// A checked binary32 wire value into the core's scalar. Call only on values that passed
/// in_range(): NaN or a huge value converted into a fixed-point S would be undefined.
template <class S>
S from_wire(float v) noexcept {
  return math::from_double<S>(static_cast<double>(v));
}

}  // namespace teleop::protocol
