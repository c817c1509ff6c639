// fixed_math: every function's max error in LSB over its whole domain against double
// (exhaustive near the origin, a dense deterministic stride over the rest of the range).
// The required accuracy in Q16.16 is sin/cos <= 4, atan2 <= 8, sqrt <= 1 LSB; the kernels are
// designed for the final rounding only (0.5 LSB), so that is what is asserted (with 1% slack
// for the kernels' ~1e-9 internal error).

#include <gtest/gtest.h>

#include <random>

#include "tests/fixed_point/fixed_test_support.hpp"

namespace teleop::math::fixed_test {
namespace {

constexpr double kRoundingOnly = 0.505;  // [LSB]
constexpr std::int64_t kRawLo = -2147483647;
constexpr std::int64_t kRawHi = 2147483647;

/// Max LSB error of f against g over raw values [lo, hi] stepping by `step`.
template <class F, class G>
double max_error(F f, G g, std::int64_t lo, std::int64_t hi, std::int64_t step) {
  double worst = 0.0;
  for (std::int64_t r = lo; r <= hi; r += step) {
    const Q x = Q::from_raw(static_cast<std::int32_t>(r));
    const double e = lsb_error(f(x), g(static_cast<double>(x)));
    worst = e > worst ? e : worst;
  }
  return worst;
}

/// Exhaustive over |raw| <= near, then a stride (scaled by TELEOP_TEST_SCALE) over the range.
template <class F, class G>
double max_error_whole_range(F f, G g) {
  const std::int64_t near = std::int64_t{1} << 21;  // |x| <= 32 (five turns)
  const double e1 = max_error(f, g, -near, near, scaled_stride(1));
  const double e2 = max_error(f, g, kRawLo, kRawHi, scaled_stride(4093));
  return e1 > e2 ? e1 : e2;
}

TEST(FixedMath, SinWithinRounding_OverTheWholeRange) {
  const double e =
      max_error_whole_range([](Q x) { return sin(x); }, [](double v) { return std::sin(v); });
  RecordProperty("max_lsb", std::to_string(e));
  EXPECT_LE(e, kRoundingOnly);
}

TEST(FixedMath, CosWithinRounding_OverTheWholeRange) {
  const double e =
      max_error_whole_range([](Q x) { return cos(x); }, [](double v) { return std::cos(v); });
  RecordProperty("max_lsb", std::to_string(e));
  EXPECT_LE(e, kRoundingOnly);
}

TEST(FixedMath, SinCosAreOddEven_BitForBit) {
  for (std::int64_t r = 1; r <= kRawHi; r += scaled_stride(10007)) {
    const Q x = Q::from_raw(static_cast<std::int32_t>(r));
    ASSERT_EQ(sin(-x), -sin(x));
    ASSERT_EQ(cos(-x), cos(x));
  }
  EXPECT_EQ(sin(Q(0)), Q(0));
  EXPECT_EQ(cos(Q(0)), Q(1));
}

TEST(FixedMath, SqrtIsCorrectlyRounded_OverTheWholeRange) {
  const auto check = [](std::int64_t r) {
    const Q y = sqrt(Q::from_raw(static_cast<std::int32_t>(r)));
    // y = round(sqrt(r 2^16)) <=> (2y - 1)^2 <= 4 r 2^16 < (2y + 1)^2, in exact integers.
    const std::int64_t t = 2 * std::int64_t{y.raw()};
    const std::int64_t n = 4 * r * 65536;
    return (t <= 1 || (t - 1) * (t - 1) <= n) && n < (t + 1) * (t + 1);
  };
  for (std::int64_t r = 0; r <= (std::int64_t{1} << 22); r += scaled_stride(1)) {
    ASSERT_TRUE(check(r)) << r;
  }
  for (std::int64_t r = 0; r <= kRawHi; r += scaled_stride(997)) {
    ASSERT_TRUE(check(r)) << r;
  }
  const double e = max_error_whole_range([](Q x) { return sqrt(x); },
                                         [](double v) { return v < 0.0 ? 0.0 : std::sqrt(v); });
  RecordProperty("max_lsb", std::to_string(e));
  EXPECT_LE(e, 0.5);
}

TEST(FixedMath, SqrtOfNegativeIsZero) {
  EXPECT_EQ(sqrt(Q(-1)), Q(0));
  EXPECT_EQ(sqrt(Q::from_raw(-1)), Q(0));
  EXPECT_EQ(sqrt(Q(4)), Q(2));
}

TEST(FixedMath, Atan2WithinRounding_OverTheWholePlane) {
  double worst = 0.0;
  const auto probe = [&worst](std::int32_t ry, std::int32_t rx) {
    const Q y = Q::from_raw(ry);
    const Q x = Q::from_raw(rx);
    const double e =
        lsb_error(atan2(y, x), std::atan2(static_cast<double>(y), static_cast<double>(x)));
    worst = e > worst ? e : worst;
  };
  // Small magnitudes (where the ratio has few bits), exhaustively on a square.
  for (std::int32_t ry = -300; ry <= 300; ++ry) {
    for (std::int32_t rx = -300; rx <= 300; rx += static_cast<std::int32_t>(scaled_stride(1))) {
      probe(ry, rx);
    }
  }
  // Dense angles on circles of radius 2^-10 .. 2^14.
  for (int k = -10; k <= 14; ++k) {
    const double radius = std::ldexp(1.0, k);
    const int n = scaled(40000);
    for (int i = 0; i < n; ++i) {
      const double a = -3.14159265358979 + 6.28318530717958 * (i + 0.5) / n;
      probe(Q(radius * std::sin(a)).raw(), Q(radius * std::cos(a)).raw());
    }
  }
  // Random pairs over the whole range.
  std::mt19937 rng(21);
  for (int i = 0; i < scaled(1000000); ++i) {
    // One operand per statement: argument evaluation order differs between targets.
    const std::int32_t ry = static_cast<std::int32_t>(rng()) >> (rng() % 31);
    const std::int32_t rx = static_cast<std::int32_t>(rng()) >> (rng() % 31);
    probe(ry, rx);
  }
  RecordProperty("max_lsb", std::to_string(worst));
  EXPECT_LE(worst, kRoundingOnly);
}

TEST(FixedMath, Atan2Conventions_MatchStd) {
  EXPECT_EQ(atan2(Q(0), Q(0)), Q(0));
  EXPECT_EQ(atan2(Q(0), Q(-1)), pi<Q>());
  EXPECT_EQ(atan2(Q(1), Q(0)), pi<Q>() / Q(2));
  EXPECT_EQ(atan2(Q(-1), Q(0)), -(pi<Q>() / Q(2)));
  EXPECT_EQ(atan2(Q(0), Q(5)), Q(0));
  for (int i = 1; i < 1000; ++i) {
    const Q y = Q::from_raw(i * 4099);
    const Q x = Q::from_raw(-i * 1777);
    ASSERT_EQ(atan2(-y, x), -atan2(y, x));  // odd in y, bit for bit
  }
}

TEST(FixedMath, AcosAsinWithinRounding_Exhaustively) {
  const double ea = max_error([](Q x) { return acos(x); }, [](double v) { return std::acos(v); },
                              -65536, 65536, 1);
  const double es = max_error([](Q x) { return asin(x); }, [](double v) { return std::asin(v); },
                              -65536, 65536, 1);
  RecordProperty("acos_max_lsb", std::to_string(ea));
  RecordProperty("asin_max_lsb", std::to_string(es));
  EXPECT_LE(ea, kRoundingOnly);
  EXPECT_LE(es, kRoundingOnly);
}

TEST(FixedMath, AcosAsinClampOutsideTheDomain) {
  EXPECT_EQ(acos(Q(1.5)), Q(0));
  EXPECT_EQ(acos(Q(-7)), pi<Q>());
  EXPECT_EQ(asin(Q(2)), pi<Q>() / Q(2));
  EXPECT_EQ(asin(Q(-30000)), -(pi<Q>() / Q(2)));
  EXPECT_EQ(safe_acos(Q(1.0001)), Q(0));
}

TEST(FixedMath, AbsFloorIsfinite_Exactly) {
  for (std::int64_t r = kRawLo; r <= kRawHi; r += scaled_stride(65537)) {
    const Q x = Q::from_raw(static_cast<std::int32_t>(r));
    ASSERT_EQ(static_cast<double>(abs(x)), std::fabs(static_cast<double>(x)));
    ASSERT_EQ(static_cast<double>(floor(x)), std::floor(static_cast<double>(x)));
    ASSERT_TRUE(isfinite(x));
  }
  EXPECT_EQ(abs(Q::from_raw(-2147483647 - 1)).raw(), Q::kRawMax);
  EXPECT_EQ(floor(Q(-0.5)), Q(-1));
  EXPECT_EQ(floor(Q::from_raw(-1)), Q(-1));
  EXPECT_EQ(floor(Q(2)), Q(2));
}

TEST(FixedMath, WrapAngleIsExact_OverTheWholeRange) {
  constexpr double kTwoPi = 6.283185307179586476925;
  double worst = 0.0;
  for (std::int64_t r = kRawLo; r <= kRawHi; r += scaled_stride(4099)) {
    const Q a = Q::from_raw(static_cast<std::int32_t>(r));
    const Q w = wrap_angle(a);
    const double got = static_cast<double>(w);
    ASSERT_GE(got, -3.14159265358979323846) << r;
    ASSERT_LT(got, 3.14159265358979323846) << r;
    // Same angle as a: the difference is a multiple of 2 pi up to the rounding.
    const double e = std::fabs(std::remainder(got - static_cast<double>(a), kTwoPi)) / kLsb;
    worst = e > worst ? e : worst;
  }
  RecordProperty("max_lsb", std::to_string(worst));
  EXPECT_LE(worst, 0.6);
  // Inside [-pi, pi) nothing changes, bit for bit.
  for (std::int32_t r = -205887; r <= 205887; r += static_cast<std::int32_t>(scaled_stride(7))) {
    ASSERT_EQ(wrap_angle(Q::from_raw(r)).raw(), r);
  }
  // The ends of the range, where the generic a - 2 pi floor((a + pi) / 2 pi) saturates.
  for (const std::int32_t r : {Q::kRawMax, Q::kRawMin, Q::kRawMax - 1}) {
    const Q a = Q::from_raw(r);
    EXPECT_LE(std::fabs(std::remainder(static_cast<double>(wrap_angle(a)) - static_cast<double>(a),
                                       kTwoPi)),
              0.6 * kLsb);
  }
}

TEST(FixedMath, GenericHelpers_InQ16) {
  EXPECT_EQ(safe_sqrt(Q(-2)), Q(0));
  EXPECT_EQ(clamp(Q(5), Q(-1), Q(1)), Q(1));
  EXPECT_EQ(square(Q(3)), Q(9));
}

TEST(FixedMath, FunctionsAreConstexpr) {
  static_assert(sqrt(Q(9)) == Q(3));
  static_assert(cos(Q(0)) == Q(1));
  static_assert(atan2(Q(1), Q(1)).raw() == 51472);  // pi/4 2^16 = 51471.85
  SUCCEED();
}

}  // namespace
}  // namespace teleop::math::fixed_test
