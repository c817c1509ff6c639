#pragma once
// <cmath>-like functions for Fixed in integer arithmetic only: sqrt, sin, cos, atan2, acos,
// asin, abs, floor, isfinite, and an exact wrap_angle. They live in teleop::math, next to the
// float/double overloads of firmware/math/scalar.hpp, so both math::sqrt(x) and ADL find them.
//
// Every transcendental is computed in an internal Q31 format (int64, 31 fraction bits) and
// rounded once to the caller's format, so in Q16.16 the error is the final rounding (0.5 LSB)
// plus a few 1e-9 of kernel error: max error ~0.5 LSB over the whole domain (docs/fixed-point.md
// has the measured figures). All work is bounded (fixed polynomial degrees; sqrt is at most 32
// steps); no tables, no floating point, no shift of a negative value.
//
// Requirements: Base of at most 32 bits and FracBits <= 30 (static_asserts below).

#include <array>
#include <bit>
#include <cstdint>
#include <limits>

#include "firmware/math/fixed_point.hpp"
#include "firmware/math/sin_cos.hpp"

namespace teleop::math {

namespace fixed_detail {

/// 2^64 / (2 pi), rounded: radians to 2^-64 turns.
inline constexpr std::uint64_t kTurnsPerRadQ64 = 2935890503282001226ULL;
inline constexpr std::int64_t kTwoPiQ31 = 13493037705LL;     ///< 2 pi * 2^31
inline constexpr std::int64_t kPiQ31 = 6746518852LL;         ///< pi * 2^31
inline constexpr std::int64_t kHalfPiQ31 = 3373259426LL;     ///< pi/2 * 2^31
inline constexpr std::int64_t kQuarterPiQ31 = 1686629713LL;  ///< pi/4 * 2^31
inline constexpr std::int64_t kTanPi8Q31 = 889516851LL;      ///< tan(pi/8) * 2^31
inline constexpr std::int64_t kOneQ31 = std::int64_t{1} << 31;

/// Taylor coefficients of sin(pi/4 t) and cos(pi/4 t) in t^2 (t in [0, 1]), Q31. Truncation
/// error < 1.2e-10, below the Q31 resolution.
inline constexpr std::array<std::int64_t, 6> kSinQ31{1686629713, -173399667, 5348082,
                                                     -78547,     673,        -4};
inline constexpr std::array<std::int64_t, 6> kCosQ31{2147483648, -662337939, 34046945,
                                                     -700062,    7711,       -53};
/// Taylor coefficients of atan(t) = t sum (-1)^k t^2k / (2k+1), |t| <= tan(pi/8), Q31.
/// Truncation error at degree 21: 6e-11.
inline constexpr std::array<std::int64_t, 11> kAtanQ31{
    2147483648, -715827883, 429496730, -306783378, 238609294, -195225786,
    165191050,  -143165577, 126322568, -113025455, 102261126};

/// a * b / 2^31 rounded (half up); |a|, |b| <= ~2^32 so the product cannot overflow.
constexpr std::int64_t mul_q31(std::int64_t a, std::int64_t b) noexcept {
  return floor_shift<std::int64_t>(a * b + (std::int64_t{1} << 30), 31);
}

/// Horner evaluation of sum c[k] u^k in Q31.
template <std::size_t N>
constexpr std::int64_t horner_q31(const std::array<std::int64_t, N>& c, std::int64_t u) noexcept {
  std::int64_t acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) {
    acc = c[k] + mul_q31(acc, u);
  }
  return acc;
}

/// sin and cos of a Q31 angle, in Q31.
struct SinCosQ31 {
  std::int64_t s;
  std::int64_t c;
};

/// sin and cos of the angle t * pi/4 for t in [0, 2^31] (Q31, i.e. the first octant).
constexpr SinCosQ31 sincos_octant(std::int64_t t) noexcept {
  const std::int64_t u = mul_q31(t, t);
  return {mul_q31(horner_q31(kSinQ31, u), t), horner_q31(kCosQ31, u)};
}

/// sin and cos of the angle `phase` * 2 pi / 2^64 (a turn fraction; wraps for free).
constexpr SinCosQ31 sincos_phase(std::uint64_t phase) noexcept {
  const auto quadrant = static_cast<unsigned>(phase >> 62);
  // Position inside the quadrant in 2^-32 quarter turns (truncated: 3.7e-10 rad).
  const std::uint64_t a = (phase >> 30) & 0xFFFFFFFFULL;
  constexpr std::uint64_t kHalf = std::uint64_t{1} << 31;
  SinCosQ31 r{};
  if (a <= kHalf) {
    r = sincos_octant(static_cast<std::int64_t>(a));
  } else {
    const SinCosQ31 m = sincos_octant(static_cast<std::int64_t>((std::uint64_t{1} << 32) - a));
    r = {m.c, m.s};  // sin(pi/2 - b) = cos(b)
  }
  switch (quadrant) {
    case 0:
      return r;
    case 1:
      return {r.c, -r.s};
    case 2:
      return {-r.s, -r.c};
    default:
      return {-r.c, r.s};
  }
}

/// The turn fraction of raw / 2^F radians (raw >= 0), in 2^-64 turns (modular arithmetic).
template <int F>
constexpr std::uint64_t phase_of(std::int64_t raw) noexcept {
  constexpr std::uint64_t kScale = round_shift(kTurnsPerRadQ64, F);
  return static_cast<std::uint64_t>(raw) * kScale;  // unsigned: wraps modulo 2^64 by definition
}

/// atan(t) for t in [0, tan(pi/8)] (Q31), in Q31.
constexpr std::int64_t atan_small(std::int64_t t) noexcept {
  return mul_q31(horner_q31(kAtanQ31, mul_q31(t, t)), t);
}

/// atan2 of (y, x) given as magnitudes (each <= 2^32) and signs, in Q31 radians, [-pi, pi].
constexpr std::int64_t atan2_q31(std::uint64_t uy, bool y_negative, std::uint64_t ux,
                                 bool x_negative) noexcept {
  if (ux == 0 && uy == 0) {
    return 0;
  }
  const bool swap = uy > ux;
  const std::uint64_t n = swap ? ux : uy;  // n <= d, d > 0
  const std::uint64_t d = swap ? uy : ux;
  std::int64_t a = 0;
  if ((n << 31) <= d * static_cast<std::uint64_t>(kTanPi8Q31)) {
    a = atan_small(static_cast<std::int64_t>((n << 31) / d));
  } else {
    // atan(r) = pi/4 - atan((1 - r) / (1 + r)) brings r in (tan(pi/8), 1] to [0, tan(pi/8)).
    a = kQuarterPiQ31 - atan_small(static_cast<std::int64_t>(((d - n) << 31) / (d + n)));
  }
  if (swap) {
    a = kHalfPiQ31 - a;
  }
  if (x_negative) {
    a = kPiQ31 - a;
  }
  return y_negative ? -a : a;
}

/// A Q31 value rounded (ties away from zero) to the Fixed format, saturated (pi does not fit
/// in Q1.30, for one).
template <class T>
constexpr T from_q31(std::int64_t v) noexcept {
  constexpr int kShift = 31 - T::kFracBits;
  const bool negative = v < 0;
  const auto m = round_shift(static_cast<std::uint64_t>(negative ? -v : v), kShift);
  const auto r =
      static_cast<std::int64_t>(m > static_cast<std::uint64_t>(T::kRawMax) ? T::kRawMax : m);
  return T::from_raw(static_cast<typename T::BaseType>(negative ? -r : r));
}

/// round(sqrt(n)) by the digit-by-digit method in U, starting at the highest power of 4 <= n
/// (found with countl_zero, a CLZ instruction on every target); n > 0.
template <class U>
constexpr U isqrt_digits(U n) noexcept {
  U rem = n;
  U res = 0;
  U bit = static_cast<U>(U{1} << ((std::numeric_limits<U>::digits - 1 - std::countl_zero(n)) & ~1));
  while (bit != 0) {
    if (rem >= res + bit) {
      rem = static_cast<U>(rem - (res + bit));
      res = static_cast<U>((res >> 1) + bit);
    } else {
      res = static_cast<U>(res >> 1);
    }
    bit = static_cast<U>(bit >> 2);
  }
  // rem = n - res^2; sqrt(n) >= res + 1/2 exactly when n >= res^2 + res + 1.
  return rem > res ? static_cast<U>(res + 1) : res;
}

/// round(sqrt(n)), exact; 32-bit arithmetic when n fits (Q16.16 arguments below 1), so the
/// common case is cheap on 32-bit cores.
constexpr std::uint64_t isqrt_rounded(std::uint64_t n) noexcept {
  if (n == 0) {
    return 0;
  }
  if (n <= 0xFFFFFFFFULL) {
    return isqrt_digits<std::uint32_t>(static_cast<std::uint32_t>(n));
  }
  return isqrt_digits<std::uint64_t>(n);
}

/// round(sqrt(m 4^k)) in 32-bit arithmetic: the digit-by-digit method over m's bit pairs,
/// then k more pairs of zeros. Needs the root below 2^30 (rem <= 2 res keeps 4 rem + 3 in
/// 32 bits at every step); Q16.16's sqrt stays below 2^24, acos/asin's at 2^29.
constexpr std::uint32_t isqrt_scaled32(std::uint32_t m, int k) noexcept {
  std::uint32_t res = 0;
  std::uint32_t rem = 0;
  const auto step = [&res, &rem](std::uint32_t digit) {
    rem = (rem << 2) | digit;
    const std::uint32_t trial = (res << 2) | 1U;
    if (rem >= trial) {
      rem -= trial;
      res = (res << 1) | 1U;
    } else {
      res <<= 1;
    }
  };
  for (int i = (32 - std::countl_zero(m) + 1) / 2; i-- > 0;) {
    step((m >> (2 * i)) & 3U);
  }
  for (int i = 0; i < k; ++i) {
    step(0U);
  }
  return rem > res ? res + 1 : res;
}

/// Compile-time guard of the formats these kernels support.
template <int F, class B>
constexpr void check_format() noexcept {
  static_assert(std::numeric_limits<B>::digits <= 31, "fixed_math supports Base of <= 32 bits");
  static_assert(F <= 30, "fixed_math supports FracBits <= 30");
}

/// The fraction bits of the acos/asin kernel's inputs: Q29 with 32-bit square roots when the
/// format allows it (F <= 16), else Q30 with 64-bit ones.
template <int F>
inline constexpr int kUnitQ = F <= 16 ? 29 : 30;

/// The unit circle's y for x = raw / 2^F clamped to [-1, 1]: sqrt(1 - x^2) in Q(kUnitQ), from
/// the exact product (1 - x)(1 + x) and a rounded integer square root.
template <int F>
constexpr std::uint64_t unit_complement(std::int64_t raw) noexcept {
  const std::int64_t one = std::int64_t{1} << F;
  const auto p = static_cast<std::uint64_t>((one - raw) * (one + raw));  // (1-x)(1+x) 2^2F
  if constexpr (F <= 16) {
    // sqrt(p 4^(29-F)); p <= 2^32, and p = 2^32 only at x = 0, where p = 2^30 4^1.
    return p > 0xFFFFFFFFULL ? isqrt_scaled32(static_cast<std::uint32_t>(p >> 2), 30 - F)
                             : isqrt_scaled32(static_cast<std::uint32_t>(p), 29 - F);
  } else {
    return isqrt_rounded(p << (60 - 2 * F));
  }
}

}  // namespace fixed_detail

/// Square root, correctly rounded (max error 0.5 LSB); negative arguments give 0 (there is
/// no NaN; callers that care use safe_sqrt, which states it).
template <int F, class B, class I>
constexpr Fixed<F, B, I> sqrt(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  if (x.raw() <= 0) {
    return Fixed<F, B, I>();
  }
  // sqrt(x) 2^F = sqrt(raw 2^F): with F even that is raw followed by F/2 pairs of zero bits
  // (with F odd, 2 raw and (F - 1)/2 pairs), all in 32-bit arithmetic while the root allows.
  const auto raw = static_cast<std::uint32_t>(x.raw());
  if constexpr (F <= 26) {
    const std::uint32_t root = (F % 2 == 0) ? fixed_detail::isqrt_scaled32(raw, F / 2)
                                            : fixed_detail::isqrt_scaled32(raw << 1, F / 2);
    return Fixed<F, B, I>::from_raw(static_cast<B>(root));
  } else {
    const auto n = static_cast<std::uint64_t>(raw) << F;
    return Fixed<F, B, I>::from_raw(static_cast<B>(fixed_detail::isqrt_rounded(n)));
  }
}

/// sine of x [rad], any x in the range (exact modular reduction of the raw value).
template <int F, class B, class I>
constexpr Fixed<F, B, I> sin(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  // Reduce |x| and restore the sign, so sin is odd bit for bit.
  const std::int64_t r = x.raw();
  const std::int64_t s = fixed_detail::sincos_phase(fixed_detail::phase_of<F>(r < 0 ? -r : r)).s;
  return fixed_detail::from_q31<Fixed<F, B, I>>(r < 0 ? -s : s);
}

/// cosine of x [rad], any x in the range.
template <int F, class B, class I>
constexpr Fixed<F, B, I> cos(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  // Reduce |x|, so cos is even bit for bit.
  const std::int64_t r = x.raw();
  return fixed_detail::from_q31<Fixed<F, B, I>>(
      fixed_detail::sincos_phase(fixed_detail::phase_of<F>(r < 0 ? -r : r)).c);
}

/// sin and cos of x from one reduction: the same bits as sin(x) and cos(x), half the work.
template <int F, class B, class I>
constexpr SinCos<Fixed<F, B, I>> sincos(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  const std::int64_t r = x.raw();
  const fixed_detail::SinCosQ31 m =
      fixed_detail::sincos_phase(fixed_detail::phase_of<F>(r < 0 ? -r : r));
  return {fixed_detail::from_q31<Fixed<F, B, I>>(r < 0 ? -m.s : m.s),
          fixed_detail::from_q31<Fixed<F, B, I>>(m.c)};
}

/// atan2(y, x) [rad] in [-pi, pi]; atan2(0, 0) = 0 and atan2(0, x < 0) = pi, as std::atan2
/// with +0.
template <int F, class B, class I>
constexpr Fixed<F, B, I> atan2(Fixed<F, B, I> y, Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  const std::int64_t ry = y.raw();
  const std::int64_t rx = x.raw();
  return fixed_detail::from_q31<Fixed<F, B, I>>(
      fixed_detail::atan2_q31(static_cast<std::uint64_t>(ry < 0 ? -ry : ry), ry < 0,
                              static_cast<std::uint64_t>(rx < 0 ? -rx : rx), rx < 0));
}

/// arccosine [rad] in [0, pi]; the argument is clamped to [-1, 1] (no NaN).
template <int F, class B, class I>
constexpr Fixed<F, B, I> acos(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  constexpr std::int64_t kOne = std::int64_t{1} << F;
  const std::int64_t r = x.raw() > kOne ? kOne : (x.raw() < -kOne ? -kOne : x.raw());
  const auto ux = static_cast<std::uint64_t>(r < 0 ? -r : r) << (fixed_detail::kUnitQ<F> - F);
  return fixed_detail::from_q31<Fixed<F, B, I>>(
      fixed_detail::atan2_q31(fixed_detail::unit_complement<F>(r), false, ux, r < 0));
}

/// arcsine [rad] in [-pi/2, pi/2]; the argument is clamped to [-1, 1] (no NaN).
template <int F, class B, class I>
constexpr Fixed<F, B, I> asin(Fixed<F, B, I> x) noexcept {
  fixed_detail::check_format<F, B>();
  constexpr std::int64_t kOne = std::int64_t{1} << F;
  const std::int64_t r = x.raw() > kOne ? kOne : (x.raw() < -kOne ? -kOne : x.raw());
  const auto uy = static_cast<std::uint64_t>(r < 0 ? -r : r) << (fixed_detail::kUnitQ<F> - F);
  return fixed_detail::from_q31<Fixed<F, B, I>>(
      fixed_detail::atan2_q31(uy, r < 0, fixed_detail::unit_complement<F>(r), false));
}

/// a wrapped to [-pi, pi) [rad] for any a in the range: values already inside are returned
/// unchanged; others have the nearest multiple of 2 pi removed in Q31 (error <= 0.5 LSB plus
/// 0.1 LSB at the ends of the Q16.16 range). More specialised than the generic wrap_angle of
/// scalar.hpp, whose rounded 2 pi and (a + pi) / 2 pi saturate near the ends of the range.
template <int F, class B, class I>
constexpr Fixed<F, B, I> wrap_angle(Fixed<F, B, I> a) noexcept {
  fixed_detail::check_format<F, B>();
  constexpr std::int64_t kScale = std::int64_t{1} << (31 - F);
  // pi rounded down to the format: raw values in [-kPiRaw, kPiRaw] are inside [-pi, pi).
  constexpr std::int64_t kPiRaw = fixed_detail::kPiQ31 / kScale;
  const std::int64_t r = a.raw();
  if (-kPiRaw <= r && r <= kPiRaw) {
    return a;
  }
  const std::int64_t x = r * kScale;  // Q31, |x| <= 2^62
  const std::int64_t n = x + fixed_detail::kPiQ31;
  // k = floor(n / 2 pi) with truncating division corrected toward minus infinity.
  std::int64_t k = n / fixed_detail::kTwoPiQ31;
  if (n % fixed_detail::kTwoPiQ31 != 0 && n < 0) {
    --k;
  }
  return fixed_detail::from_q31<Fixed<F, B, I>>(x - k * fixed_detail::kTwoPiQ31);
}

/// |x|, saturating (the raw minimum maps to +max).
template <int F, class B, class I>
constexpr Fixed<F, B, I> abs(Fixed<F, B, I> x) noexcept {
  return x.raw() < 0 ? -x : x;
}

/// The largest integer <= x.
template <int F, class B, class I>
constexpr Fixed<F, B, I> floor(Fixed<F, B, I> x) noexcept {
  const I whole = fixed_detail::floor_shift<I>(static_cast<I>(x.raw()), F);
  return Fixed<F, B, I>::from_raw(static_cast<B>(whole * (I{1} << F)));
}

/// Always true: every fixed-point value is a finite number.
template <int F, class B, class I>
constexpr bool isfinite(Fixed<F, B, I>) noexcept {
  return true;
}

}  // namespace teleop::math
