#pragma once
// Shared helpers of the fixed-point tests: the Q16.16 type, its LSB, error in LSB against a
// double oracle, and loop scaling by TELEOP_TEST_SCALE (0.1 under ASan).

#include <cmath>
#include <cstdint>

#include "firmware/math/scalar.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::math::fixed_test {

using Q = Q16_16;
/// One LSB of Q16.16 [value units].
inline constexpr double kLsb = ScalarTraits<Q>::kEpsilon;

/// |x - exact| in LSB.
inline double lsb_error(Q x, double exact) {
  return std::fabs(static_cast<double>(x) - exact) / kLsb;
}

using test_support::scaled;
using test_support::test_scale;

/// A sweep stride: `nominal` at scale 1, proportionally coarser at smaller scales, at least 1.
inline std::int64_t scaled_stride(std::int64_t nominal) {
  const double s = static_cast<double>(nominal) / test_scale();
  return s < 1.0 ? 1 : static_cast<std::int64_t>(s);
}

}  // namespace teleop::math::fixed_test
