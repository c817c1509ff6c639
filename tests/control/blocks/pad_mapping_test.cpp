// classify_pad and PadShaper (firmware/control/pad_mapping.hpp) on their own: the right
// pad's dominant-axis direction with its margin, and M_pad (dead zone, saturation, expo).
// Most values are binary fractions, so the expected results are exact in every scalar.

#include "firmware/control/pad_mapping.hpp"

#include <gtest/gtest.h>

#include <array>

#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;
using block_testing::tol;

template <class S>
std::array<S, 2> pad(double x, double y) {
  return {c<S>(x), c<S>(y)};
}

/// Dead zone 0.25, saturation 0.75, expo 0.5: n = 2 (r - 0.25), f = n / 2 + n^3 / 2.
template <class S>
PadShaper<S> binary_shaper() {
  return PadShaper<S>{c<S>(0.25), c<S>(0.75), c<S>(0.5)};
}

// ---- classify_pad ------------------------------------------------------------------------

TEST(ClassifyPad, NotPressed_IsNoneWhateverTheDeflection) {
  EXPECT_EQ(classify_pad(pad<double>(0.0, 1.0), false, 0.2), PadDirection::kNone);
  EXPECT_EQ(classify_pad(pad<double>(-1.0, 0.0), false, 0.2), PadDirection::kNone);
}

TEST(ClassifyPad, DominantAxisGivesTheFourDirections) {
  EXPECT_EQ(classify_pad(pad<double>(0.1, 0.9), true, 0.2), PadDirection::kUp);
  EXPECT_EQ(classify_pad(pad<double>(-0.1, -0.9), true, 0.2), PadDirection::kDown);
  EXPECT_EQ(classify_pad(pad<double>(0.9, -0.1), true, 0.2), PadDirection::kRight);
  EXPECT_EQ(classify_pad(pad<double>(-0.9, 0.1), true, 0.2), PadDirection::kLeft);
}

TEST(ClassifyPad, LeadExactlyAtTheMarginIsNone_AndJustPastItCounts) {
  const double margin = 0.25;
  // |y| - |x| == margin: inside the dead band (a strict lead is needed)
  EXPECT_EQ(classify_pad(pad<double>(0.25, 0.5), true, margin), PadDirection::kNone);
  EXPECT_EQ(classify_pad(pad<double>(-0.5, 0.25), true, margin), PadDirection::kNone);
  // one part in 2^20 past it
  const double eps = 1.0 / (1 << 20);
  EXPECT_EQ(classify_pad(pad<double>(0.25, 0.5 + eps), true, margin), PadDirection::kUp);
  EXPECT_EQ(classify_pad(pad<double>(-0.5 - eps, 0.25), true, margin), PadDirection::kLeft);
}

TEST(ClassifyPad, ExactDiagonalAndCentreAreNone_EvenWithZeroMargin) {
  EXPECT_EQ(classify_pad(pad<double>(0.7, 0.7), true, 0.0), PadDirection::kNone);
  EXPECT_EQ(classify_pad(pad<double>(0.0, 0.0), true, 0.0), PadDirection::kNone);
}

// ---- PadShaper ---------------------------------------------------------------------------

TEST(PadShaper, FractionIsZeroUpToAndAtTheDeadZone_AndPositiveJustPastIt) {
  const PadShaper<double> s = binary_shaper<double>();
  EXPECT_EQ(s.fraction(0.0), 0.0);
  EXPECT_EQ(s.fraction(0.125), 0.0);
  EXPECT_EQ(s.fraction(0.25), 0.0);
  const double eps = 1.0 / (1 << 20);
  // n = 2 eps: f = eps + 4 eps^3
  EXPECT_DOUBLE_EQ(s.fraction(0.25 + eps), eps + 4.0 * eps * eps * eps);
}

TEST(PadShaper, FractionIsOneAtAndBeyondSaturation_AndBelowOneJustInside) {
  const PadShaper<double> s = binary_shaper<double>();
  EXPECT_EQ(s.fraction(0.75), 1.0);
  EXPECT_EQ(s.fraction(1.0), 1.0);
  EXPECT_EQ(s.fraction(1.5), 1.0);  // |u| of a diagonal
  EXPECT_LT(s.fraction(0.75 - 1.0 / (1 << 20)), 1.0);
}

TEST(PadShaper, ExpoBlendsLinearAndCubic) {
  // n = 0.5 at r = 0.5: linear 0.5, cubic 0.125
  EXPECT_EQ((PadShaper<double>{0.25, 0.75, 0.0}.fraction(0.5)), 0.5);
  EXPECT_EQ((PadShaper<double>{0.25, 0.75, 1.0}.fraction(0.5)), 0.125);
  EXPECT_EQ((PadShaper<double>{0.25, 0.75, 0.5}.fraction(0.5)), 0.3125);
}

TEST(PadShaper, FractionIsMonotoneAndWithinZeroOne_OverTheWholePad) {
  const PadShaper<double> s{0.15, 0.95, 0.5};  // the defaults (docs/control-loop.md)
  double prev = 0.0;
  for (int k = 0; k <= 1500; ++k) {
    const double r = k / 1000.0;
    const double f = s.fraction(r);
    ASSERT_GE(f, prev) << "r = " << r;
    ASSERT_GE(f, 0.0);
    ASSERT_LE(f, 1.0);
    prev = f;
  }
}

TEST(PadShaper, MapKeepsTheDirection_AndScalesTheMagnitudeToTheFraction) {
  const PadShaper<double> s = binary_shaper<double>();
  // |(0.375, 0.5)| = 0.625 -> n = 0.75, f = 0.375 + 0.2109375 = 0.5859375
  const auto m = s.map(pad<double>(0.375, 0.5));
  // (0.375, 0.5) * 0.5859375 / 0.625
  EXPECT_EQ(m[0], 0.3515625);
  EXPECT_EQ(m[1], 0.46875);
}

TEST(PadShaper, MapOfAFullDiagonalStaysOnTheUnitCircle) {
  const PadShaper<double> s{0.15, 0.95, 0.5};
  const auto m = s.map(pad<double>(1.0, 1.0));
  EXPECT_NEAR(m[0], 0.70710678118654752, 1e-15);
  EXPECT_NEAR(m[1], 0.70710678118654752, 1e-15);
  EXPECT_LE(m[0] * m[0] + m[1] * m[1], 1.0 + 1e-15);
}

TEST(PadShaper, MapInsideTheDeadZoneIsExactlyZero) {
  const PadShaper<double> s = binary_shaper<double>();
  const auto m = s.map(pad<double>(-0.125, 0.125));
  EXPECT_EQ(m[0], 0.0);
  EXPECT_EQ(m[1], 0.0);
}

TEST(PadShaper, MapAxisIsOdd) {
  const PadShaper<double> s = binary_shaper<double>();
  EXPECT_EQ(s.map_axis(0.5), 0.3125);
  EXPECT_EQ(s.map_axis(-0.5), -0.3125);
  EXPECT_EQ(s.map_axis(-1.0), -1.0);
  EXPECT_EQ(s.map_axis(-0.25), 0.0);
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class PadMappingTyped : public ::testing::Test {};
TYPED_TEST_SUITE(PadMappingTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(PadMappingTyped, ClassifyAndShapeGiveTheSameBinaryValues_InEveryScalar) {
  using S = TypeParam;
  EXPECT_EQ(classify_pad(pad<S>(0.25, 0.5), true, c<S>(0.25)), PadDirection::kNone);
  EXPECT_EQ(classify_pad(pad<S>(0.25, 0.5625), true, c<S>(0.25)), PadDirection::kUp);
  EXPECT_EQ(classify_pad(pad<S>(0.5625, -0.25), true, c<S>(0.25)), PadDirection::kRight);
  const PadShaper<S> s = binary_shaper<S>();
  EXPECT_EQ(d(s.fraction(c<S>(0.25))), 0.0);
  EXPECT_EQ(d(s.fraction(c<S>(0.5))), 0.3125);
  EXPECT_EQ(d(s.fraction(c<S>(0.75))), 1.0);
  EXPECT_EQ(d(s.map_axis(c<S>(-0.5))), -0.3125);
  const auto m = s.map(pad<S>(0.375, 0.5));
  EXPECT_NEAR(d(m[0]), 0.3515625, tol<S>());
  EXPECT_NEAR(d(m[1]), 0.46875, tol<S>());
}

}  // namespace
}  // namespace teleop::control
