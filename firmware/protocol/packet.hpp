#pragma once
// What every packet on the onboard link shares: the result codes, the 12-byte header
// (magic, version, flags, length, sequence) and the CRC-32 trailer. Layouts: docs/protocol.md.
//
// Checks run in a fixed order, so each corruption has one answer: size, magic, version,
// length, CRC, then the values. A packet is accepted only if every check passes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "firmware/math/scalar.hpp"
#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/crc32.hpp"

namespace teleop::protocol {

/// Outcome of encode or decode.
enum class ProtocolStatus : std::uint8_t {
  kOk = 0,
  kTooShort = 1,    ///< buffer smaller than the packet (encode) or than its length (decode)
  kBadMagic = 2,    ///< not this packet type
  kBadVersion = 3,  ///< a layout version this build does not speak
  kBadLength = 4,   ///< length field or datagram size differs from the layout's size
  kBadCrc = 5,      ///< CRC-32 mismatch: corrupted in transit
  kBadValue = 6,    ///< a field is NaN/Inf, out of its range, or a reserved bit is set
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
    case ProtocolStatus::kBadVersion:
      return "bad_version";
    case ProtocolStatus::kBadLength:
      return "bad_length";
    case ProtocolStatus::kBadCrc:
      return "bad_crc";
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

/// Result of a decode: `value` is meaningful only when status is kOk (else default).
template <class T>
struct DecodeResult {
  ProtocolStatus status = ProtocolStatus::kOk;
  T value{};
  constexpr bool ok() const noexcept { return status == ProtocolStatus::kOk; }
};

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderBytes = 12;
inline constexpr std::size_t kCrcBytes = 4;

/// Header field offsets [bytes].
inline constexpr std::size_t kOffMagic = 0;
inline constexpr std::size_t kOffVersion = 4;
inline constexpr std::size_t kOffFlags = 5;
inline constexpr std::size_t kOffLength = 6;
inline constexpr std::size_t kOffSequence = 8;

/// Four ASCII bytes as the little-endian u32 they are on the wire.
constexpr std::uint32_t magic(char a, char b, char c, char d) noexcept {
  return static_cast<std::uint32_t>(static_cast<std::uint8_t>(a)) |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(d)) << 24;
}

/// Writes the header of a `size`-byte packet (size includes header and CRC).
constexpr void put_header(std::span<std::uint8_t> b, std::uint32_t packet_magic, std::size_t size,
                          std::uint32_t sequence) noexcept {
  put_u32(b, kOffMagic, packet_magic);
  put_u8(b, kOffVersion, kProtocolVersion);
  put_u8(b, kOffFlags, 0);
  put_u16(b, kOffLength, static_cast<std::uint16_t>(size));
  put_u32(b, kOffSequence, sequence);
}

/// Appends the CRC-32 of the first size - 4 bytes as the last four.
constexpr void put_crc(std::span<std::uint8_t> b, std::size_t size) noexcept {
  put_u32(b, size - kCrcBytes, crc32(b.first(size - kCrcBytes)));
}

/// Checks size, magic, version, flags, length and CRC of a packet of fixed `size` bytes.
constexpr ProtocolStatus check_frame(std::span<const std::uint8_t> b, std::uint32_t packet_magic,
                                     std::size_t size) noexcept {
  if (b.size() < kHeaderBytes + kCrcBytes) {
    return ProtocolStatus::kTooShort;
  }
  if (get_u32(b, kOffMagic) != packet_magic) {
    return ProtocolStatus::kBadMagic;
  }
  if (get_u8(b, kOffVersion) != kProtocolVersion) {
    return ProtocolStatus::kBadVersion;
  }
  if (get_u16(b, kOffLength) != size) {
    return ProtocolStatus::kBadLength;
  }
  if (b.size() < size) {
    return ProtocolStatus::kTooShort;  // truncated in transit
  }
  if (b.size() > size) {
    return ProtocolStatus::kBadLength;  // trailing bytes: not one packet per datagram
  }
  if (get_u32(b, size - kCrcBytes) != crc32(b.first(size - kCrcBytes))) {
    return ProtocolStatus::kBadCrc;
  }
  if (get_u8(b, kOffFlags) != 0) {
    return ProtocolStatus::kBadValue;  // reserved in version 1
  }
  return ProtocolStatus::kOk;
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
