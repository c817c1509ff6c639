// HandSpeedMeter (firmware/control/hand_speed.hpp) on its own: each hand's speed from two
// consecutive new samples (distance / ticks between them), kept over repeated samples, and
// zero across a gap longer than the link timeout or an unusable pose.

#include "firmware/control/hand_speed.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;
using block_testing::tol;

constexpr std::uint32_t kTimeout = 50;  // 0.1 s at 500 Hz
constexpr double kDt = 0.002;

template <class S>
MappedHand<S> hand(double x, double y = 0.0, double z = 0.0, bool usable = true) {
  MappedHand<S> h;
  h.pose.pose.translation = math::Vec3<S>(c<S>(x), c<S>(y), c<S>(z));
  h.pose.valid = usable;
  h.pose.tracked = true;
  return h;
}

template <class S>
std::array<MappedHand<S>, 2> hands(const MappedHand<S>& l, const MappedHand<S>& r) {
  return {l, r};
}

TEST(HandSpeedMeter, TheFirstSampleHasNoSpeed) {
  HandSpeedMeter<double> m(kDt, kTimeout);
  const auto v = m.step(hands(hand<double>(0.3), hand<double>(-0.3)), true);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
}

TEST(HandSpeedMeter, SpeedIsTheDistanceOverTheTicksSinceTheLastNewSample) {
  // GIVEN a sample, then three repeated ticks, then a new sample 4 ticks (8 ms) later
  HandSpeedMeter<double> m(kDt, kTimeout);
  m.step(hands(hand<double>(0.0), hand<double>(0.0)), true);
  for (int k = 0; k < 3; ++k) {
    m.step(hands(hand<double>(0.0), hand<double>(0.0)), false);
  }
  // WHEN the left hand moved (3, 4, 0) mm: 5 mm
  const auto v = m.step(hands(hand<double>(0.003, 0.004), hand<double>(0.0)), true);
  // THEN 5 mm / 8 ms = 0.625 m/s; the right hand did not move
  EXPECT_NEAR(v[0], 0.625, 1e-12);
  EXPECT_EQ(v[1], 0.0);
}

TEST(HandSpeedMeter, RepeatedSamplesKeepTheLastSpeed) {
  HandSpeedMeter<double> m(kDt, kTimeout);
  m.step(hands(hand<double>(0.0), hand<double>(0.0)), true);
  const auto v = m.step(hands(hand<double>(0.001), hand<double>(0.0)), true);
  ASSERT_NEAR(v[0], 0.5, 1e-12);
  for (int k = 0; k < 10; ++k) {
    // a repeated tick carries no motion, whatever its pose says
    EXPECT_NEAR(m.step(hands(hand<double>(0.5), hand<double>(0.0)), false)[0], 0.5, 1e-12);
  }
}

TEST(HandSpeedMeter, AGapOfExactlyTheTimeoutIsStillASpeed_OneTickMoreIsNot) {
  HandSpeedMeter<double> at(kDt, kTimeout);
  at.step(hands(hand<double>(0.0), hand<double>(0.0)), true);
  for (std::uint32_t k = 1; k < kTimeout; ++k) {
    at.step(hands(hand<double>(0.0), hand<double>(0.0)), false);
  }
  // 50 ticks after the last sample: 0.01 m / 0.1 s
  EXPECT_NEAR(at.step(hands(hand<double>(0.01), hand<double>(0.0)), true)[0], 0.1, 1e-12);

  HandSpeedMeter<double> past(kDt, kTimeout);
  past.step(hands(hand<double>(0.0), hand<double>(0.0)), true);
  for (std::uint32_t k = 1; k <= kTimeout; ++k) {
    past.step(hands(hand<double>(0.0), hand<double>(0.0)), false);
  }
  EXPECT_EQ(past.step(hands(hand<double>(0.01), hand<double>(0.0)), true)[0], 0.0);
  // and the sample after the gap is the new reference
  EXPECT_NEAR(past.step(hands(hand<double>(0.011), hand<double>(0.0)), true)[0], 0.5, 1e-12);
}

TEST(HandSpeedMeter, AnUnusablePoseHasNoSpeed_NorHasTheFirstUsableOneAfterIt) {
  HandSpeedMeter<double> m(kDt, kTimeout);
  m.step(hands(hand<double>(0.0), hand<double>(0.0)), true);
  m.step(hands(hand<double>(0.001), hand<double>(0.001)), true);
  const auto lost = m.step(hands(hand<double>(0.002, 0, 0, false), hand<double>(0.002)), true);
  EXPECT_EQ(lost[0], 0.0);
  EXPECT_NEAR(lost[1], 0.5, 1e-12);  // the other hand is measured on
  const auto back = m.step(hands(hand<double>(0.5), hand<double>(0.003)), true);
  EXPECT_EQ(back[0], 0.0);  // no reference: not a 250 m/s hand
  const auto next = m.step(hands(hand<double>(0.501), hand<double>(0.004)), true);
  EXPECT_NEAR(next[0], 0.5, 1e-12);
}

template <class S>
class HandSpeedMeterTyped : public ::testing::Test {};
TYPED_TEST_SUITE(HandSpeedMeterTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(HandSpeedMeterTyped, SpeedOverTwoTicks_InEveryScalar) {
  using S = TypeParam;
  // a 0.125 s tick (exact in Q16.16): (0.375, 0.5, 0) m over 2 ticks = 0.625 / 0.25 s
  HandSpeedMeter<S> m(c<S>(0.125), kTimeout);
  m.step(hands(hand<S>(0.0), hand<S>(1.0)), true);
  m.step(hands(hand<S>(0.0), hand<S>(1.0)), false);
  const auto v = m.step(hands(hand<S>(0.375, 0.5), hand<S>(1.0)), true);
  EXPECT_NEAR(d(v[0]), 2.5, tol<S>());
  EXPECT_EQ(d(v[1]), 0.0);
}

}  // namespace
}  // namespace teleop::control
