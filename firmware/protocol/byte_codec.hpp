#pragma once
// Explicit little-endian encoding of integers and IEEE-754 binary32 floats at fixed offsets,
// so that the wire layout never depends on the host's endianness, padding or struct layout
// (no memcpy of structs). Callers check the buffer size once per packet; these trap only
// through std::span's own bounds in debug builds.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace teleop::protocol {

/// Writes `v` at `at` [byte offset].
constexpr void put_u8(std::span<std::uint8_t> b, std::size_t at, std::uint8_t v) noexcept {
  b[at] = v;
}

/// Writes `v` little-endian at `at`.
constexpr void put_u16(std::span<std::uint8_t> b, std::size_t at, std::uint16_t v) noexcept {
  b[at] = static_cast<std::uint8_t>(v & 0xFFU);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

/// Writes `v` little-endian at `at`.
constexpr void put_u32(std::span<std::uint8_t> b, std::size_t at, std::uint32_t v) noexcept {
  for (std::size_t i = 0; i < 4; ++i) {
    b[at + i] = static_cast<std::uint8_t>((v >> (8U * i)) & 0xFFU);
  }
}

/// Writes `v` little-endian at `at`.
constexpr void put_u64(std::span<std::uint8_t> b, std::size_t at, std::uint64_t v) noexcept {
  for (std::size_t i = 0; i < 8; ++i) {
    b[at + i] = static_cast<std::uint8_t>((v >> (8U * i)) & 0xFFU);
  }
}

/// Writes the binary32 bit pattern of `v` little-endian at `at`.
constexpr void put_f32(std::span<std::uint8_t> b, std::size_t at, float v) noexcept {
  put_u32(b, at, std::bit_cast<std::uint32_t>(v));
}

/// Reads the byte at `at`.
constexpr std::uint8_t get_u8(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  return b[at];
}

/// Reads a little-endian u16 at `at`.
constexpr std::uint16_t get_u16(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

/// Reads a little-endian u32 at `at`.
constexpr std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    v |= static_cast<std::uint32_t>(b[at + i]) << (8U * i);
  }
  return v;
}

/// Reads a little-endian u64 at `at`.
constexpr std::uint64_t get_u64(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    v |= static_cast<std::uint64_t>(b[at + i]) << (8U * i);
  }
  return v;
}

/// Reads a little-endian binary32 at `at`.
constexpr float get_f32(std::span<const std::uint8_t> b, std::size_t at) noexcept {
  return std::bit_cast<float>(get_u32(b, at));
}

}  // namespace teleop::protocol
