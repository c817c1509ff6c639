#pragma once
// The scalar layer: every kinematic and control template calls its math through these
// functions (teleop::math::sqrt, ...), never std:: directly, so that float, double and the
// fixed-point type (firmware/math/fixed_point.hpp, overloads in this namespace) instantiate
// the same code. Constants enter through from_double<S>() so the conversion is explicit.

#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/math/sin_cos.hpp"

namespace teleop::math {

// clang-format off
inline float  sqrt(float x) noexcept { return std::sqrt(x); }
inline double sqrt(double x) noexcept { return std::sqrt(x); }
inline float  sin(float x) noexcept { return std::sin(x); }
inline double sin(double x) noexcept { return std::sin(x); }
inline float  cos(float x) noexcept { return std::cos(x); }
inline double cos(double x) noexcept { return std::cos(x); }
inline float  atan2(float y, float x) noexcept { return std::atan2(y, x); }
inline double atan2(double y, double x) noexcept { return std::atan2(y, x); }
inline float  acos(float x) noexcept { return std::acos(x); }
inline double acos(double x) noexcept { return std::acos(x); }
inline float  asin(float x) noexcept { return std::asin(x); }
inline double asin(double x) noexcept { return std::asin(x); }
inline float  abs(float x) noexcept { return std::fabs(x); }
inline double abs(double x) noexcept { return std::fabs(x); }
inline float  floor(float x) noexcept { return std::floor(x); }
inline double floor(double x) noexcept { return std::floor(x); }
inline bool   isfinite(float x) noexcept { return std::isfinite(x); }
inline bool   isfinite(double x) noexcept { return std::isfinite(x); }
// clang-format on

/// Explicit conversion of a compile-time constant (or a host-side double) into S.
template <class S>
constexpr S from_double(double v) noexcept {
  return static_cast<S>(v);
}

/// Explicit conversion out of S, for logs, tests and the host only.
template <class S>
constexpr double to_double(S v) noexcept {
  return static_cast<double>(v);
}

template <class S>
constexpr S pi() noexcept {
  return from_double<S>(3.14159265358979323846);
}

template <class S>
constexpr S square(S x) noexcept {
  return x * x;
}

template <class S>
constexpr S clamp(S x, S lo, S hi) noexcept {
  return x < lo ? lo : (hi < x ? hi : x);
}

template <class S>
constexpr S min(S a, S b) noexcept {
  return b < a ? b : a;
}

template <class S>
constexpr S max(S a, S b) noexcept {
  return a < b ? b : a;
}

/// sin and cos of one angle. The generic form calls both; the fixed-point overload
/// (fixed_math.hpp) reduces the angle once for the two, with bits identical to sin and cos.
template <class S>
SinCos<S> sincos(S x) noexcept {
  return {sin(x), cos(x)};
}

/// acos with its argument clamped to [-1, 1], so rounding never produces NaN.
template <class S>
S safe_acos(S c) noexcept {
  return acos(clamp(c, from_double<S>(-1.0), from_double<S>(1.0)));
}

/// sqrt of max(x, 0), so rounding never produces NaN.
template <class S>
S safe_sqrt(S x) noexcept {
  return x < S(0) ? S(0) : sqrt(x);
}

/// Wraps an angle to [-pi, pi) [rad]. Bounded work: one floor, no loop.
template <class S>
S wrap_angle(S a) noexcept {
  const S two_pi = from_double<S>(2.0 * 3.14159265358979323846);
  return a - two_pi * floor((a + pi<S>()) / two_pi);
}

/// Tolerances that make sense for S: the representable resolution near 1.
template <class S>
struct ScalarTraits {
  static constexpr bool kIsFixedPoint = false;
  /// Smallest meaningful difference near 1.
  static constexpr double kEpsilon = static_cast<double>(std::numeric_limits<S>::epsilon());
};

}  // namespace teleop::math

// The fixed-point scalar and its functions come after the float/double overloads and before
// any template that calls math::sqrt etc.: a qualified call in a template sees only the
// overloads declared before the template's definition.
#include "firmware/math/fixed_math.hpp"
#include "firmware/math/fixed_point.hpp"

namespace teleop::math {

/// Fixed point: the resolution is one LSB everywhere (not only near 1).
template <int F, class B, class I>
struct ScalarTraits<Fixed<F, B, I>> {
  static constexpr bool kIsFixedPoint = true;
  /// One LSB [value units].
  static constexpr double kEpsilon = 1.0 / static_cast<double>(std::int64_t{1} << F);
};

}  // namespace teleop::math
