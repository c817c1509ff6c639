// TrackingMonitor (firmware/control/tracking_monitor.hpp) on its own: a sample is tracked
// when it is usable and has not moved farther than the jump threshold since the previous
// tracked sample. Positions are binary fractions, exact in every scalar.

#include "firmware/control/tracking_monitor.hpp"

#include <gtest/gtest.h>

#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;

template <class S>
MappedPose<S> at(double x, double y = 0.0, double z = 0.0, bool valid = true, bool tracked = true) {
  MappedPose<S> p;
  p.pose.translation = math::Vec3<S>(c<S>(x), c<S>(y), c<S>(z));
  p.valid = valid;
  p.tracked = tracked;
  return p;
}

template <class S>
class TrackingMonitorTyped : public ::testing::Test {};
TYPED_TEST_SUITE(TrackingMonitorTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(TrackingMonitorTyped, FirstUsableSampleIsTracked_WhereverItIs) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  EXPECT_TRUE(m.step(at<S>(5.0, -3.0, 1.0)));
}

TYPED_TEST(TrackingMonitorTyped, AMoveOfExactlyTheThresholdIsTracked_JustPastItIsAJump) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  ASSERT_TRUE(m.step(at<S>(0.0)));
  EXPECT_TRUE(m.step(at<S>(0.125)));
  EXPECT_TRUE(m.step(at<S>(0.125, 0.0, 0.125)));
  EXPECT_FALSE(m.step(at<S>(0.25 + 1.0 / 4096.0, 0.0, 0.125)));
}

TYPED_TEST(TrackingMonitorTyped, TheJumpIsEuclidean_NotPerAxis) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  ASSERT_TRUE(m.step(at<S>(0.0)));
  // 0.1 m on two axes each (below 0.125) is 0.141 m
  EXPECT_FALSE(m.step(at<S>(0.1, 0.1, 0.0)));
}

TYPED_TEST(TrackingMonitorTyped, AStillOrSlowPoseStaysTracked) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(m.step(at<S>(0.0625 * k))) << "sample " << k;  // 6 cm per sample
  }
}

TYPED_TEST(TrackingMonitorTyped, InvalidOrUntrackedIsLost_AndForgetsTheReference) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  ASSERT_TRUE(m.step(at<S>(0.0)));
  EXPECT_FALSE(m.step(at<S>(0.0, 0.0, 0.0, false, true)));  // invalid
  EXPECT_TRUE(m.step(at<S>(2.0)));  // after a loss, a far first sample is not a jump
  EXPECT_FALSE(m.step(at<S>(2.0, 0.0, 0.0, true, false)));  // untracked
  EXPECT_TRUE(m.step(at<S>(-1.0)));
}

TYPED_TEST(TrackingMonitorTyped, TheJumpedPositionBecomesTheReference) {
  using S = TypeParam;
  TrackingMonitor<S> m(c<S>(0.125));
  ASSERT_TRUE(m.step(at<S>(0.0)));
  ASSERT_FALSE(m.step(at<S>(1.0)));
  // a re-localised pose that stays is tracked from its next sample on ...
  EXPECT_TRUE(m.step(at<S>(1.0625)));
  // ... and a one-sample spike is two jumps: out and back
  EXPECT_FALSE(m.step(at<S>(3.0)));
  EXPECT_FALSE(m.step(at<S>(1.0625)));
}

}  // namespace
}  // namespace teleop::control
