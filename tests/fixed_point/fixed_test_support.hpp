#pragma once
// Shared helpers of the fixed-point tests: the Q16.16 type, its LSB, error in LSB against a
// double oracle, and loop scaling by TELEOP_TEST_SCALE (0.1 under ASan).

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "firmware/math/scalar.hpp"

namespace teleop::math::fixed_test {

using Q = Q16_16;
/// One LSB of Q16.16 [value units].
inline constexpr double kLsb = ScalarTraits<Q>::kEpsilon;

/// |x - exact| in LSB.
inline double lsb_error(Q x, double exact) {
  return std::fabs(static_cast<double>(x) - exact) / kLsb;
}

/// TELEOP_TEST_SCALE, or 1 when unset or not a positive number.
inline double test_scale() {
  const char* s = std::getenv("TELEOP_TEST_SCALE");
  const double v = s != nullptr ? std::atof(s) : 1.0;
  return v > 0.0 ? v : 1.0;
}

/// A sweep stride: `nominal` at scale 1, proportionally coarser at smaller scales, at least 1.
inline std::int64_t scaled_stride(std::int64_t nominal) {
  const double s = static_cast<double>(nominal) / test_scale();
  return s < 1.0 ? 1 : static_cast<std::int64_t>(s);
}

/// A loop count: `nominal` at scale 1, at least 1.
inline int scaled_count(int nominal) {
  const double n = static_cast<double>(nominal) * test_scale();
  return n < 1.0 ? 1 : static_cast<int>(n);
}

}  // namespace teleop::math::fixed_test
