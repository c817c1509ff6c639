#pragma once
// The fixed-point scalar: Fixed<FracBits, Base, Intermediate>, in the API shape of fpm
// (explicit conversions in and out, <cmath>-like free functions in firmware/math/fixed_math.hpp
// found by qualified math:: calls and by ADL), so the templates written for float and double
// instantiate with it unchanged.
//
// Overflow policy: SATURATING. Every operation that can leave the range (+, -, *, /, unary -,
// conversions in) clamps to [-max, +max], symmetric so that negating a saturated value is exact
// and odd functions stay odd. Division by zero gives +max for x > 0, -max for x < 0 and 0 for 0.
// A control loop must never wrap; a clamped value is a bounded, visible error.
//
// Rounding: * and / are rounded to nearest, ties away from zero, through the Intermediate type
// (symmetric: (-a) * b == -(a * b) bit for bit). + and - are exact inside the range.
//
// Bit-exactness: the arithmetic uses integers only and never relies on implementation-defined
// behaviour (right shifts of negative values are floor divisions by the C++20 standard), so the
// bits are identical on x86, aarch64 and Cortex-M. Only the conversions from float/double touch
// floating point, and those are exact IEEE operations (scaling by a power of two, truncation),
// identical on every IEEE target.

#include <compare>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace teleop::math {

namespace fixed_detail {

/// floor(v / 2^s). C++20 defines >> of a negative value as exactly this (two's complement,
/// rounding down), so it is one arithmetic shift on every target, bit-identical.
template <class I>
constexpr I floor_shift(I v, int s) noexcept {
  return static_cast<I>(v >> s);
}

/// round(m / 2^s) for a magnitude m, ties away from zero; s >= 0.
template <class U>
constexpr U round_shift(U m, int s) noexcept {
  return s == 0 ? m : static_cast<U>((m + (U(1) << (s - 1))) >> s);
}

}  // namespace fixed_detail

/// A signed binary fixed-point number: value = raw / 2^FracBits, raw held in Base, products
/// and quotients formed in Intermediate (which must hold twice Base's bits). Q16.16 is
/// Fixed<16>: range +-32767.99998, resolution 2^-16 = 1.53e-5. Trivial, like float: value
/// initialisation (`Fixed{}`, `Fixed()`, `std::array<Fixed, N> a{}`) gives zero, default
/// initialisation leaves the value indeterminate, so an Eigen matrix that is about to be
/// assigned is not zero-filled first (on the Cortex-M3 that memset was 3 % of a tick).
template <int FracBits, class Base = std::int32_t, class Intermediate = std::int64_t>
class Fixed {
  static_assert(std::is_integral_v<Base> && std::is_signed_v<Base>, "Base: signed integer");
  static_assert(std::is_integral_v<Intermediate> && std::is_signed_v<Intermediate>,
                "Intermediate: signed integer");
  static_assert(FracBits > 0 && FracBits < std::numeric_limits<Base>::digits,
                "FracBits must leave at least one integer bit");
  static_assert(std::numeric_limits<Intermediate>::digits >=
                    2 * std::numeric_limits<Base>::digits + 1,
                "Intermediate must hold the product of two Base values");
  static_assert(std::numeric_limits<Intermediate>::digits + 1 >=
                    std::numeric_limits<Base>::digits + FracBits + 2,
                "Intermediate must hold a dividend shifted by FracBits (with a rounding bit)");

  using Unsigned = std::make_unsigned_t<Intermediate>;

 public:
  using BaseType = Base;
  using IntermediateType = Intermediate;
  static constexpr int kFracBits = FracBits;
  /// Largest raw value; saturation is symmetric, so the smallest saturated raw is -kRawMax.
  static constexpr Base kRawMax = std::numeric_limits<Base>::max();
  static constexpr Base kRawMin = static_cast<Base>(-kRawMax);
  /// The raw value of 1.
  static constexpr Base kRawOne = static_cast<Base>(Base(1) << FracBits);

  /// Trivial (see the class comment): Fixed{} is zero.
  constexpr Fixed() noexcept = default;

  /// From an integer, saturating to the range.
  template <std::integral I>
  requires(!std::same_as<I, bool>) explicit constexpr Fixed(I v) noexcept : raw_(from_integer(v)) {}

  /// From a double, rounded to nearest (ties away from zero), saturating; NaN gives 0.
  explicit constexpr Fixed(double v) noexcept : raw_(from_floating(v)) {}

  /// From a float, exactly as from the same value as a double.
  explicit constexpr Fixed(float v) noexcept : raw_(from_floating(static_cast<double>(v))) {}

  /// The number whose raw representation is r (no scaling, no saturation).
  static constexpr Fixed from_raw(Base r) noexcept {
    Fixed f;
    f.raw_ = r;
    return f;
  }

  /// The raw representation: value * 2^FracBits.
  constexpr Base raw() const noexcept { return raw_; }

  /// Exact (every raw value is a double when Base has at most 53 bits).
  explicit constexpr operator double() const noexcept {
    return static_cast<double>(raw_) / static_cast<double>(kRawOne);
  }

  /// Rounded to nearest float (one IEEE rounding, through the exact double).
  explicit constexpr operator float() const noexcept {
    return static_cast<float>(static_cast<double>(*this));
  }

  /// Truncated toward zero like a float-to-int conversion, saturated to I's range.
  template <std::integral I>
  requires(!std::same_as<I, bool>) explicit constexpr operator I() const noexcept {
    const Base whole = static_cast<Base>(raw_ / kRawOne);  // division truncates toward zero
    if (std::cmp_greater(whole, std::numeric_limits<I>::max())) {
      return std::numeric_limits<I>::max();
    }
    if (std::cmp_less(whole, std::numeric_limits<I>::min())) {
      return std::numeric_limits<I>::min();
    }
    return static_cast<I>(whole);
  }

  /// Saturating negation (the raw minimum, reachable only through from_raw, maps to +max).
  constexpr Fixed operator-() const noexcept {
    return from_raw(raw_ < kRawMin ? kRawMax : static_cast<Base>(-raw_));
  }
  constexpr Fixed operator+() const noexcept { return *this; }

  /// Saturating sum (exact inside the range).
  [[gnu::always_inline]] friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    return from_raw(
        saturate(static_cast<Intermediate>(a.raw_) + static_cast<Intermediate>(b.raw_)));
  }

  /// Saturating difference (exact inside the range).
  [[gnu::always_inline]] friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    return from_raw(
        saturate(static_cast<Intermediate>(a.raw_) - static_cast<Intermediate>(b.raw_)));
  }

  /// Saturating product, rounded to nearest, ties away from zero.
  [[gnu::always_inline]] friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    const Intermediate p = static_cast<Intermediate>(a.raw_) * static_cast<Intermediate>(b.raw_);
    const bool negative = p < 0;
    return from_raw(from_magnitude(negative, fixed_detail::round_shift(magnitude(p), FracBits)));
  }

  /// Saturating quotient, rounded to nearest, ties away from zero. x / 0 is +max for x > 0,
  /// -max for x < 0 and 0 for x = 0.
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept {
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    if (b.raw_ == 0) {
      return from_raw(a.raw_ == 0 ? Base(0) : (a.raw_ < 0 ? kRawMin : kRawMax));
    }
    const Unsigned num = magnitude(static_cast<Intermediate>(a.raw_)) << FracBits;
    const Unsigned den = magnitude(static_cast<Intermediate>(b.raw_));
    // round(num / den) = floor((2 num + den) / (2 den)), exact in unsigned arithmetic.
    const Unsigned q = static_cast<Unsigned>((Unsigned(2) * num + den) / (Unsigned(2) * den));
    return from_raw(from_magnitude(negative, q));
  }

  constexpr Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  constexpr Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  constexpr Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }
  constexpr Fixed& operator/=(Fixed b) noexcept { return *this = *this / b; }

  /// Ordering and equality are those of the raw values.
  // clang-tidy 14 false positive on a defaulted <=> (the 0 of its synthesised comparison).
  constexpr auto operator<=>(const Fixed&) const noexcept =
      default;  // NOLINT(modernize-use-nullptr)
  constexpr bool operator==(const Fixed&) const noexcept = default;

 private:
  static constexpr Base saturate(Intermediate v) noexcept {
    if (v > static_cast<Intermediate>(kRawMax)) {
      return kRawMax;
    }
    if (v < static_cast<Intermediate>(kRawMin)) {
      return kRawMin;
    }
    return static_cast<Base>(v);
  }

  /// |v| as an unsigned value; well defined for the most negative v.
  static constexpr Unsigned magnitude(Intermediate v) noexcept {
    return v < 0 ? static_cast<Unsigned>(Unsigned(0) - static_cast<Unsigned>(v))
                 : static_cast<Unsigned>(v);
  }

  /// The raw value with magnitude m and the given sign, saturated.
  static constexpr Base from_magnitude(bool negative, Unsigned m) noexcept {
    if (m > static_cast<Unsigned>(kRawMax)) {
      return negative ? kRawMin : kRawMax;
    }
    const Base b = static_cast<Base>(m);
    return negative ? static_cast<Base>(-b) : b;
  }

  template <std::integral I>
  static constexpr Base from_integer(I v) noexcept {
    constexpr Base kMaxWhole = static_cast<Base>(kRawMax / kRawOne);
    if (std::cmp_greater(v, kMaxWhole)) {
      return kRawMax;
    }
    if (std::cmp_less(v, -kMaxWhole)) {
      return kRawMin;
    }
    // Multiplication, not a shift, so negative values are well defined everywhere.
    return static_cast<Base>(static_cast<Intermediate>(v) * static_cast<Intermediate>(kRawOne));
  }

  static constexpr Base from_floating(double v) noexcept {
    if (v != v) {
      return Base(0);  // NaN: no fixed-point NaN exists; zero is the bounded choice
    }
    const double x = v * static_cast<double>(kRawOne);  // exact: a power-of-two scale
    if (x >= static_cast<double>(kRawMax)) {
      return kRawMax;
    }
    if (x <= static_cast<double>(kRawMin)) {
      return kRawMin;
    }
    Intermediate t = static_cast<Intermediate>(x);   // truncates toward zero
    const double frac = x - static_cast<double>(t);  // exact
    if (frac >= 0.5) {
      ++t;
    } else if (frac <= -0.5) {
      --t;
    }
    return saturate(t);
  }

  Base raw_;  // no initialiser: keeps the type trivial (value initialisation zeroes it)
};

/// The format the core ships in: 15 integer bits, 16 fraction bits, 64-bit intermediate.
using Q16_16 = Fixed<16>;

/// True for any Fixed<...>.
template <class T>
inline constexpr bool kIsFixed = false;
template <int F, class B, class I>
inline constexpr bool kIsFixed<Fixed<F, B, I>> = true;

}  // namespace teleop::math

namespace std {

/// numeric_limits for Fixed, shaped like a floating type's: min() is the smallest positive
/// value, lowest() = -max() (saturation is symmetric); no infinity, no NaN.
template <int F, class B, class I>
class numeric_limits<teleop::math::Fixed<F, B, I>> {
  using T = teleop::math::Fixed<F, B, I>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = true;
  static constexpr bool has_infinity = false;
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr bool is_bounded = true;
  static constexpr bool is_modulo = false;
  static constexpr int radix = 2;
  static constexpr int digits = numeric_limits<B>::digits;
  static constexpr int digits10 = numeric_limits<B>::digits10;
  static constexpr float_round_style round_style = round_to_nearest;
  static constexpr T min() noexcept { return T::from_raw(B(1)); }
  static constexpr T max() noexcept { return T::from_raw(T::kRawMax); }
  static constexpr T lowest() noexcept { return T::from_raw(T::kRawMin); }
  static constexpr T epsilon() noexcept { return T::from_raw(B(1)); }
  static constexpr T round_error() noexcept { return T::from_raw(static_cast<B>(T::kRawOne / 2)); }
  static constexpr T infinity() noexcept { return max(); }
  static constexpr T quiet_NaN() noexcept { return T(); }
  static constexpr T signaling_NaN() noexcept { return T(); }
  static constexpr T denorm_min() noexcept { return min(); }
};

}  // namespace std
