#pragma once
// Helpers for the unit tests of the control blocks on their own (no Core): the scalars a
// generic block is instantiated for, readable names for typed tests, conversions in and out
// of S, and a tolerance per scalar.

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "firmware/math/fixed_point.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::control::block_testing {

using Q16 = math::Q16_16;

/// Every scalar a generic block is built for.
using Scalars = ::testing::Types<double, float, Q16>;

/// Typed-test names "double", "float", "q16_16" (the default needs RTTI, which is off).
struct ScalarNames {
  template <class S>
  static std::string GetName(int /*index*/) {
    if constexpr (std::is_same_v<S, double>) {
      return "double";
    } else if constexpr (std::is_same_v<S, float>) {
      return "float";
    } else {
      return "q16_16";
    }
  }
};

/// A constant in S.
template <class S>
S c(double v) {
  return math::from_double<S>(v);
}

/// A value of S in double (for assertions).
template <class S>
double d(S v) {
  return math::to_double(v);
}

/// The rounding a short computation may accumulate in S (a few ulps near 1).
template <class S>
double tol() {
  if constexpr (std::is_same_v<S, double>) {
    return 1e-12;
  } else if constexpr (std::is_same_v<S, float>) {
    return 1e-5;
  } else {
    return 8.0 * math::ScalarTraits<S>::kEpsilon;  // 8 LSB of Q16.16: 1.2e-4
  }
}

}  // namespace teleop::control::block_testing
