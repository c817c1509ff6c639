#pragma once
// Loop scaling for the tests: TELEOP_TEST_SCALE (the ASan and aarch64 presets set 0.1)
// multiplies the size of randomized and long loops, so slow builds run the same tests shorter.

#include <concepts>
#include <cstdlib>

namespace teleop::test_support {

/// TELEOP_TEST_SCALE, or 1 when unset or not a positive number.
inline double test_scale() {
  const char* s = std::getenv("TELEOP_TEST_SCALE");
  const double f = s != nullptr ? std::atof(s) : 1.0;
  return f > 0.0 ? f : 1.0;
}

/// A loop count: n times the test scale, truncated, at least 1 (in n's own integer type).
template <std::integral I>
I scaled(I n) {
  const I m = static_cast<I>(static_cast<double>(n) * test_scale());
  return m < I{1} ? I{1} : m;
}

}  // namespace teleop::test_support
