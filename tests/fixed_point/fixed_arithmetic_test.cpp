// Fixed arithmetic: conversions, saturation, rounding of * and / against exact oracles
// (an __int128 integer oracle over the whole range, double where it is exact).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <type_traits>

#include "tests/fixed_point/fixed_test_support.hpp"

namespace teleop::math::fixed_test {
namespace {

constexpr std::int32_t kMax = Q::kRawMax;
constexpr std::int32_t kMin = Q::kRawMin;  // symmetric saturation: -kMax

// The API is usable in constant expressions and the type is a plain value.
static_assert(Q(1).raw() == 65536);
static_assert((Q(3) * Q(0.5)).raw() == 98304);
static_assert(std::is_trivially_copyable_v<Q>);
static_assert(sizeof(Q) == 4);
static_assert(Q() == Q(0));

// GCC's 128-bit integer (x86-64, aarch64 hosts): the exact oracle for 62-bit products.
__extension__ typedef __int128 I128;

/// round(num / den), ties away from zero, saturated to [kMin, kMax]: the exact oracle.
std::int32_t oracle_round_div(I128 num, I128 den) {
  const bool neg = (num < 0) != (den < 0);
  const I128 n = num < 0 ? -num : num;
  const I128 d = den < 0 ? -den : den;
  I128 q = (2 * n + d) / (2 * d);
  if (neg) q = -q;
  if (q > kMax) return kMax;
  if (q < kMin) return kMin;
  return static_cast<std::int32_t>(q);
}

TEST(FixedConversion, FromIntegerIsExact_AndSaturates) {
  EXPECT_EQ(Q(7).raw(), 7 * 65536);
  EXPECT_EQ(Q(-32767).raw(), -32767 * 65536);
  EXPECT_EQ(Q(32768).raw(), kMax);
  EXPECT_EQ(Q(-32768).raw(), kMin);
  EXPECT_EQ(Q(std::int64_t{1} << 40).raw(), kMax);
  EXPECT_EQ(Q(std::numeric_limits<std::uint64_t>::max()).raw(), kMax);
  EXPECT_EQ(Q(std::numeric_limits<std::int64_t>::min()).raw(), kMin);
}

TEST(FixedConversion, FromDoubleRoundsToNearest_TiesAwayFromZero) {
  EXPECT_EQ(Q(0.5 / 65536.0).raw(), 1);
  EXPECT_EQ(Q(-0.5 / 65536.0).raw(), -1);
  EXPECT_EQ(Q(0.49 / 65536.0).raw(), 0);
  EXPECT_EQ(Q(1.5 / 65536.0).raw(), 2);
  EXPECT_EQ(Q(3.14159265358979).raw(), 205887);  // pi * 2^16 = 205887.42
  EXPECT_EQ(Q(-3.14159265358979).raw(), -205887);
  EXPECT_EQ(Q(2.5f).raw(), Q(2.5).raw());
}

TEST(FixedConversion, FromDoubleSaturates_AndNaNGivesZero) {
  EXPECT_EQ(Q(1e300).raw(), kMax);
  EXPECT_EQ(Q(-1e300).raw(), kMin);
  EXPECT_EQ(Q(std::numeric_limits<double>::infinity()).raw(), kMax);
  EXPECT_EQ(Q(-std::numeric_limits<double>::infinity()).raw(), kMin);
  EXPECT_EQ(Q(std::numeric_limits<double>::quiet_NaN()).raw(), 0);
  EXPECT_EQ(Q(32767.99999).raw(), kMax);
}

TEST(FixedConversion, OutIsExactToDouble_TruncatesToInt) {
  std::mt19937 rng(11);
  for (int i = 0; i < scaled(100000); ++i) {
    const auto r = static_cast<std::int32_t>(rng());
    const Q x = Q::from_raw(r);
    EXPECT_EQ(static_cast<double>(x), static_cast<double>(r) / 65536.0);
    EXPECT_EQ(Q(static_cast<double>(x)).raw(), r == -2147483647 - 1 ? kMin : r);
    EXPECT_EQ(static_cast<int>(x), static_cast<int>(static_cast<double>(x)));
  }
  EXPECT_EQ(static_cast<float>(Q(0.25)), 0.25f);
  EXPECT_EQ(static_cast<std::int8_t>(Q(1000)), 127);  // saturated to the target type
  EXPECT_EQ(static_cast<std::int8_t>(Q(-1000)), -128);
}

TEST(FixedArithmetic, AddSubAreExact_AndSaturate) {
  std::mt19937 rng(12);
  for (int i = 0; i < scaled(200000); ++i) {
    const auto a = static_cast<std::int32_t>(rng());
    const auto b = static_cast<std::int32_t>(rng());
    const std::int64_t s = std::int64_t{a} + b;
    const std::int64_t d = std::int64_t{a} - b;
    const auto sat = [](std::int64_t v) {
      return static_cast<std::int32_t>(v > kMax ? kMax : (v < kMin ? kMin : v));
    };
    EXPECT_EQ((Q::from_raw(a) + Q::from_raw(b)).raw(), sat(s));
    EXPECT_EQ((Q::from_raw(a) - Q::from_raw(b)).raw(), sat(d));
  }
  EXPECT_EQ((Q(30000) + Q(30000)).raw(), kMax);
  EXPECT_EQ((Q(-30000) - Q(30000)).raw(), kMin);
}

TEST(FixedArithmetic, NegationSaturates_AtTheRawMinimum) {
  EXPECT_EQ((-Q::from_raw(-2147483647 - 1)).raw(), kMax);
  EXPECT_EQ((-Q::from_raw(kMin)).raw(), kMax);
  EXPECT_EQ((-Q(2)).raw(), -131072);
}

TEST(FixedArithmetic, MultiplyIsRoundedExactly_OverTheWholeRange) {
  std::mt19937 rng(13);
  for (int i = 0; i < scaled(300000); ++i) {
    const auto a = static_cast<std::int32_t>(rng());
    const auto b = static_cast<std::int32_t>(rng()) >> (rng() % 24);
    const std::int32_t expected = oracle_round_div(static_cast<I128>(a) * b, 65536);
    ASSERT_EQ((Q::from_raw(a) * Q::from_raw(b)).raw(), expected) << a << " * " << b;
  }
}

TEST(FixedArithmetic, MultiplyMatchesDouble_WithinHalfLsb) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-181.0, 181.0);  // products stay in range
  for (int i = 0; i < scaled(200000); ++i) {
    const Q a(u(rng));
    const Q b(u(rng));
    // a and b are exact doubles and their product has < 53 significant bits.
    EXPECT_LE(lsb_error(a * b, static_cast<double>(a) * static_cast<double>(b)), 0.5);
  }
}

TEST(FixedArithmetic, MultiplyRoundsTiesAwayFromZero_Symmetrically) {
  const Q half_lsb_product = Q::from_raw(1) * Q(0.5);  // exactly 0.5 LSB
  EXPECT_EQ(half_lsb_product.raw(), 1);
  EXPECT_EQ((Q::from_raw(-1) * Q(0.5)).raw(), -1);
  EXPECT_EQ((Q::from_raw(3) * Q(0.5)).raw(), 2);
  EXPECT_EQ((Q::from_raw(-3) * Q(0.5)).raw(), -2);
  std::mt19937 rng(15);
  for (int i = 0; i < scaled(100000); ++i) {
    const Q a = Q::from_raw(static_cast<std::int32_t>(rng()) / 2);
    const Q b = Q::from_raw(static_cast<std::int32_t>(rng()) >> 16);
    EXPECT_EQ(((-a) * b).raw(), (-(a * b)).raw());
  }
}

TEST(FixedArithmetic, MultiplySaturates) {
  EXPECT_EQ((Q(200) * Q(200)).raw(), kMax);
  EXPECT_EQ((Q(-200) * Q(200)).raw(), kMin);
  EXPECT_EQ((Q::from_raw(-2147483647 - 1) * Q::from_raw(-2147483647 - 1)).raw(), kMax);
}

TEST(FixedArithmetic, DivideIsRoundedExactly_OverTheWholeRange) {
  std::mt19937 rng(16);
  for (int i = 0; i < scaled(300000); ++i) {
    const auto a = static_cast<std::int32_t>(rng()) >> (rng() % 31);
    auto b = static_cast<std::int32_t>(rng()) >> (rng() % 31);
    if (b == 0) b = 1;
    const std::int32_t expected = oracle_round_div(static_cast<I128>(a) * 65536, b);
    ASSERT_EQ((Q::from_raw(a) / Q::from_raw(b)).raw(), expected) << a << " / " << b;
  }
}

TEST(FixedArithmetic, DivideMatchesDouble_WithinHalfLsb) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> num(-1000.0, 1000.0);
  std::uniform_real_distribution<double> den(0.05, 100.0);
  for (int i = 0; i < scaled(200000); ++i) {
    const Q a(num(rng));
    const double magnitude = den(rng);  // drawn before the sign on every target
    const Q b(magnitude * (rng() % 2 == 0 ? 1.0 : -1.0));
    EXPECT_LE(lsb_error(a / b, static_cast<double>(a) / static_cast<double>(b)), 0.5 + 1e-9);
  }
}

TEST(FixedArithmetic, DivideByZeroSaturates_ZeroOverZeroIsZero) {
  EXPECT_EQ((Q(1) / Q(0)).raw(), kMax);
  EXPECT_EQ((Q::from_raw(1) / Q(0)).raw(), kMax);
  EXPECT_EQ((Q(-3) / Q(0)).raw(), kMin);
  EXPECT_EQ((Q(0) / Q(0)).raw(), 0);
  EXPECT_EQ((Q(30000) / Q(0.001)).raw(), kMax);  // overflow, not wrap
  EXPECT_EQ((Q(-30000) / Q(0.001)).raw(), kMin);
}

TEST(FixedArithmetic, CompoundOpsMatchBinaryOps) {
  Q x(1.25);
  x += Q(2);
  EXPECT_EQ(x, Q(3.25));
  x -= Q(0.25);
  EXPECT_EQ(x, Q(3));
  x *= Q(1.5);
  EXPECT_EQ(x, Q(4.5));
  x /= Q(-2);
  EXPECT_EQ(x, Q(-2.25));
}

TEST(FixedArithmetic, ComparisonsOrderLikeTheValues) {
  EXPECT_LT(Q(-1), Q(0));
  EXPECT_GT(Q(0.5), Q::from_raw(32767));
  EXPECT_LE(Q(2), Q(2));
  EXPECT_NE(Q(2), Q::from_raw(131073));
  EXPECT_TRUE((Q(1) <=> Q(2)) < 0);
}

TEST(FixedLimits, NumericLimitsDescribeTheSaturatedRange) {
  using L = std::numeric_limits<Q>;
  EXPECT_TRUE(L::is_specialized);
  EXPECT_EQ(L::max().raw(), kMax);
  EXPECT_EQ(L::lowest().raw(), -kMax);
  EXPECT_EQ(L::epsilon().raw(), 1);
  EXPECT_EQ(ScalarTraits<Q>::kEpsilon, 1.0 / 65536.0);
  EXPECT_TRUE(ScalarTraits<Q>::kIsFixedPoint);
  EXPECT_FALSE(ScalarTraits<double>::kIsFixedPoint);
}

TEST(FixedFormats, OtherFormatsWork_Q8_24AndInt16Base) {
  using Q8 = Fixed<24>;
  EXPECT_EQ((Q8(1.5) * Q8(-2)).raw(), -3 * (1 << 24));
  EXPECT_EQ((Q8(100) * Q8(2)).raw(), Q8::kRawMax);
  using H = Fixed<8, std::int16_t, std::int32_t>;  // Q7.8 in 16 bits
  EXPECT_EQ((H(1.5) * H(2.25)).raw(), static_cast<std::int16_t>(864));
  EXPECT_EQ((H(100) + H(100)).raw(), H::kRawMax);
  EXPECT_EQ((H(1) / H(3)).raw(), static_cast<std::int16_t>(85));
  // The functions serve every format up to 30 fraction bits, saturating what does not fit.
  using Q1 = Fixed<30>;  // range +-2: acos(-1) = pi saturates
  EXPECT_EQ(acos(Q1(-1)).raw(), Q1::kRawMax);
  EXPECT_NEAR(static_cast<double>(sin(Q8(1.0))), std::sin(1.0), 1.0 / (1 << 24));
  EXPECT_NEAR(static_cast<double>(sqrt(Q8(2.0))), std::sqrt(2.0), 0.5 / (1 << 24));
  EXPECT_NEAR(static_cast<double>(acos(H(0.5))), std::acos(0.5), 0.5 / (1 << 8));
}

}  // namespace
}  // namespace teleop::math::fixed_test
