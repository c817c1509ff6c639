#pragma once
// The bit-exactness golden of the fixed-point layer: a fixed, seeded sequence of Fixed
// operations (arithmetic, saturation, conversions and every fixed_math function) whose raw
// result bits are hashed. The same hash must come out on every target (x86, aarch64,
// Cortex-M4F/M3); tests/fixed_point asserts kFixedSelftestGolden on the host and the target
// images can call fixed_selftest_hash() at run time. Header-only, no heap, no Eigen.

#include <cstdint>

#include "firmware/math/fixed_math.hpp"

namespace teleop::math {

/// The seed of the golden sequence.
inline constexpr std::uint32_t kFixedSelftestSeed = 0x2545F491U;
/// The number of rounds of the golden sequence (each hashes 20 results).
inline constexpr int kFixedSelftestRounds = 256;
/// fixed_selftest_hash() with the default seed and rounds, as computed on x86-64 and aarch64;
/// every target must reproduce it bit for bit.
inline constexpr std::uint32_t kFixedSelftestGolden = 0x56FA6DDBU;

namespace fixed_selftest_detail {

/// FNV-1a over the four bytes of v, little-endian by value (not by memory layout).
constexpr std::uint32_t fnv1a(std::uint32_t h, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) {
    h ^= (v >> (8 * i)) & 0xFFU;
    h *= 16777619U;
  }
  return h;
}

/// xorshift32: a deterministic operand stream.
constexpr std::uint32_t next(std::uint32_t& s) noexcept {
  s ^= s << 13;
  s ^= s >> 17;
  s ^= s << 5;
  return s;
}

/// An operand of `bits` significant bits (sign included) from the stream; two's complement
/// conversion by value, so identical on every target.
constexpr std::int32_t operand(std::uint32_t& s, int bits) noexcept {
  const std::uint32_t u = next(s) >> (32 - bits);
  const std::uint32_t half = std::uint32_t{1} << (bits - 1);
  return static_cast<std::int32_t>(static_cast<std::int64_t>(u) - static_cast<std::int64_t>(half));
}

}  // namespace fixed_selftest_detail

/// Hash of the raw bits of a fixed sequence of Q16.16 operations. Pure integer work: the
/// result is the same on every conforming C++20 target, at compile time and at run time.
constexpr std::uint32_t fixed_selftest_hash(std::uint32_t seed = kFixedSelftestSeed,
                                            int rounds = kFixedSelftestRounds) noexcept {
  namespace d = fixed_selftest_detail;
  using Q = Q16_16;
  std::uint32_t h = 2166136261U;
  std::uint32_t s = seed == 0 ? 1U : seed;
  const auto put = [&h](Q v) { h = d::fnv1a(h, static_cast<std::uint32_t>(v.raw())); };
  // Conversions and the saturation corners once.
  put(Q(3.14159265358979323846));
  put(Q(-2.5));
  put(Q(1e9));
  put(Q(-1e9));
  put(Q(40000));
  put(Q(-7));
  put(Q::from_raw(Q::kRawMax) + Q(1));
  put(Q::from_raw(Q::kRawMin) - Q(1));
  put(Q(300) * Q(300));
  put(Q(1) / Q(0));
  put(Q(-1) / Q(0));
  put(-Q::from_raw(-2147483647 - 1));
  for (int i = 0; i < rounds; ++i) {
    const Q a = Q::from_raw(d::operand(s, 32));  // anywhere in the range
    const Q b = Q::from_raw(d::operand(s, 24));  // |b| < 128
    const Q c = Q::from_raw(d::operand(s, 18));  // |c| < 2: inside asin/acos's domain
    put(a + b);
    put(a - b);
    put(a * b);
    put(b * c);
    put(a / b);
    put(c / b);
    put(sqrt(a));
    put(sqrt(abs(b)));
    put(sin(a));
    put(cos(a));
    put(sin(b));
    put(cos(c));
    put(atan2(a, b));
    put(atan2(c, b));
    put(acos(c));
    put(asin(c));
    put(floor(a));
    put(floor(c));
    put(Q(static_cast<int>(b)));
    put(Q(static_cast<double>(c) * 0.5));
  }
  return h;
}

}  // namespace teleop::math
