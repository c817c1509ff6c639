#pragma once
// Rounding that works in constant expressions (std::lround is not constexpr in C++20).

#include <cstdint>

namespace teleop::math {

/// x rounded to the nearest integer, halves up, for 0 <= x < 2^32. Unlike
/// static_cast<uint32_t>(x + 0.5) it is exact: x + 0.5 can round up in double (for
/// x = 0.49999999999999994 it gives 1), while x - floor(x) is exact.
[[nodiscard]] constexpr std::uint32_t round_to_u32(double x) noexcept {
  const auto whole = static_cast<std::uint32_t>(x);
  return x - static_cast<double>(whole) >= 0.5 ? whole + 1U : whole;
}

}  // namespace teleop::math
