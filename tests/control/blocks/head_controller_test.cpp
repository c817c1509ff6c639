// HeadController (firmware/control/head_control.hpp) on its own: headset rotation (REP-103
// body axes) -> R_h Rot_y(+30 deg) -> rotation low-pass -> pan = atan2(f_y, f_x),
// tilt = atan2(-f_z, |f_xy|) of the forward axis f -> clamp to the soft limits -> rate limit.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <type_traits>

#include "firmware/control/head_control.hpp"
#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;

constexpr double kDt = 0.002;
constexpr double kOffset = 0.52359877559829887;  // 30 deg (Table I)
const robots::HeadSpec& kTiagoHead = robots::kTiagoSpec.head;
/// A cutoff whose alpha = 1 - exp(-2 pi 1e6 0.002) is exactly 1: the filter passes through.
constexpr double kNoFilterHz = 1e6;

/// TIAGo's head limits with a head fast enough (1000 rad/s) never to be rate limited.
robots::HeadSpec fast_tiago_head() {
  robots::HeadSpec h = kTiagoHead;
  h.max_velocity_radps = 1000.0;
  return h;
}

template <class S>
HeadIn<S> headset(const math::Mat3<S>& r, bool usable = true) {
  return HeadIn<S>{r, usable};
}

/// Headset yawed by `yaw` (left positive) and pitched down by `pitch` (REP-103 body axes).
template <class S>
HeadIn<S> looking(double yaw, double pitch = 0.0) {
  return headset<S>(math::rot_z(c<S>(yaw)) * math::rot_y(c<S>(pitch)));
}

TEST(HeadController, LevelHeadsetLooksDownByTheOffset_OnTheFirstTickWithoutAFilterTransient) {
  // GIVEN the head reset at the offset's own tilt (no rate limit in play)
  HeadController<double> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({0.0, kOffset});
  // WHEN the first headset sample is level
  const HeadOut<double> out = head.step(looking<double>(0.0));
  // THEN the filter starts at the sample: tilt is the 30 deg offset at once, pan 0
  EXPECT_NEAR(out.pan_tilt_rad[0], 0.0, 1e-12);
  EXPECT_NEAR(out.pan_tilt_rad[1], kOffset, 1e-12);
  EXPECT_EQ(out.limits, 0U);
}

TEST(HeadController, FilterMovesAlphaOfTheRemainingAngleEachTick) {
  // GIVEN a head settled on a level headset
  const double alpha = 1.0 - std::exp(-2.0 * 3.14159265358979323846 * 4.0 * kDt);  // 0.049
  HeadController<double> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({0.0, kOffset});
  head.step(looking<double>(0.0));
  // WHEN the headset yaws by 0.1 rad (first step 0.0049 rad: below the 0.006 rad rate limit)
  const double yaw = 0.1;
  // THEN pan_k = yaw (1 - (1 - alpha)^k) while the remaining angle is above math::slerp's
  // normalised-lerp switch (0.063 rad: the first 8 ticks), and the tilt stays the offset
  for (int k = 1; k <= 8; ++k) {
    const HeadOut<double> out = head.step(looking<double>(yaw));
    EXPECT_NEAR(out.pan_tilt_rad[0], yaw * (1.0 - std::pow(1.0 - alpha, k)), 1e-12) << k;
    EXPECT_NEAR(out.pan_tilt_rad[1], kOffset, 1e-12) << k;
    EXPECT_EQ(out.limits, 0U) << k;
  }
}

TEST(HeadController, RateLimitTakesCeilOfAngleOverMaxStepTicks_AndFlagsOnlyLimitedTicks) {
  // GIVEN a head at (0, 0) and a level headset: the tilt must travel the whole 30 deg
  HeadController<double> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({0.0, 0.0});
  const double step = kTiagoHead.max_velocity_radps * kDt;  // 0.006 rad
  // THEN 87 ticks of exactly one step (0.522 rad) and the 88th arrives: ceil(0.5236 / 0.006)
  for (int k = 1; k <= 87; ++k) {
    const HeadOut<double> out = head.step(looking<double>(0.0));
    ASSERT_NEAR(out.pan_tilt_rad[1], k * step, 1e-12) << "tick " << k;
    ASSERT_EQ(out.limits, io::kLimitJointVelocity) << "tick " << k;
  }
  const HeadOut<double> last = head.step(looking<double>(0.0));
  EXPECT_NEAR(last.pan_tilt_rad[1], kOffset, 1e-12);
  EXPECT_EQ(last.limits, 0U);
}

TEST(HeadController, PanJustInsideItsLimitIsFollowed_JustPastItClampsAndFlags) {
  const double hi = kTiagoHead.pan_upper_rad;  // 75 deg - 0.07 rad
  HeadController<double> inside(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  inside.reset({0.0, kOffset});
  const HeadOut<double> in = inside.step(looking<double>(hi - 1e-6));
  EXPECT_NEAR(in.pan_tilt_rad[0], hi - 1e-6, 1e-12);
  EXPECT_EQ(in.limits & io::kLimitHeadPan, 0U);

  HeadController<double> past(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  past.reset({0.0, kOffset});
  const HeadOut<double> out = past.step(looking<double>(hi + 1e-6));
  EXPECT_EQ(out.pan_tilt_rad[0], hi);
  EXPECT_NE(out.limits & io::kLimitHeadPan, 0U);
  EXPECT_NEAR(out.pan_unclamped_rad, hi + 1e-6, 1e-12);  // what the pan-limit assist reads
}

TEST(HeadController, PanClampsSymmetricallyOnTheRight) {
  HeadController<double> head(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  head.reset({0.0, kOffset});
  const HeadOut<double> out = head.step(looking<double>(-1.5));
  EXPECT_EQ(out.pan_tilt_rad[0], kTiagoHead.pan_lower_rad);
  EXPECT_NE(out.limits & io::kLimitHeadPan, 0U);
  EXPECT_NEAR(out.pan_unclamped_rad, -1.5, 1e-12);
}

TEST(HeadController, TiltClampsLookingDownAndUp_WithTheOffsetAdded) {
  // (each head starts at 0 so that the one-tick move 0 + (limit - 0) lands exactly on it)
  // Looking 0.3 rad down: 0.3 + 0.5236 = 0.8236 > tilt_upper = 45 deg - 0.07 = 0.7154
  HeadController<double> down(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  down.reset({0.0, 0.0});
  const HeadOut<double> d_out = down.step(looking<double>(0.0, 0.3));
  EXPECT_EQ(d_out.pan_tilt_rad[1], kTiagoHead.tilt_upper_rad);
  EXPECT_EQ(d_out.limits, io::kLimitHeadTilt);
  // Looking 1.6 rad up: -1.6 + 0.5236 = -1.0764 < tilt_lower = -60 deg + 0.07 = -0.9772
  HeadController<double> up(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  up.reset({0.0, 0.0});
  const HeadOut<double> u_out = up.step(looking<double>(0.0, -1.6));
  EXPECT_EQ(u_out.pan_tilt_rad[1], kTiagoHead.tilt_lower_rad);
  EXPECT_EQ(u_out.limits, io::kLimitHeadTilt);
  // 1.5 rad up: -0.9764, just inside
  HeadController<double> edge(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  edge.reset({0.0, 0.0});
  const HeadOut<double> e_out = edge.step(looking<double>(0.0, -1.5));
  EXPECT_NEAR(e_out.pan_tilt_rad[1], kOffset - 1.5, 1e-12);
  EXPECT_EQ(e_out.limits, 0U);
}

TEST(HeadController, UnusableInputHoldsTheCommand_AndLeavesTheFilterUntouched) {
  HeadController<double> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({0.0, kOffset});
  const HeadOut<double> settled = head.step(looking<double>(0.0));
  const auto filter_state = head.filter().state();
  for (int k = 0; k < 10; ++k) {
    const HeadOut<double> out = head.step(headset(math::rot_z(0.5), false));
    EXPECT_EQ(out.pan_tilt_rad, settled.pan_tilt_rad);
    EXPECT_EQ(out.pan_unclamped_rad, settled.pan_tilt_rad[0]);
    EXPECT_EQ(out.limits, 0U);
  }
  EXPECT_EQ(head.filter().state(), filter_state);
}

TEST(HeadController, ResetClampsTheMeasuredHeadIntoTheLimits) {
  HeadController<double> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({2.0, -2.0});
  const HeadOut<double> out = head.step(headset<double>(math::Mat3<double>::Identity(), false));
  EXPECT_EQ(out.pan_tilt_rad[0], kTiagoHead.pan_upper_rad);
  EXPECT_EQ(out.pan_tilt_rad[1], kTiagoHead.tilt_lower_rad);
}

TEST(HeadController, G1FixedCameraNeverMoves_AndReportsThePanLimitWhenTheOperatorTurns) {
  // G1: pan pinned at 0, tilt at the camera's 0.8308 rad pitch, max velocity 0.
  const robots::HeadSpec& g1 = robots::kG1Spec.head;
  HeadController<double> head(g1, kOffset, 4.0, kDt);
  head.reset({0.0, g1.tilt_lower_rad});
  for (int k = 0; k < 50; ++k) {
    const HeadOut<double> out = head.step(looking<double>(0.4, 0.2));
    ASSERT_EQ(out.pan_tilt_rad[0], 0.0);
    ASSERT_EQ(out.pan_tilt_rad[1], g1.tilt_lower_rad);
    ASSERT_NE(out.limits & io::kLimitHeadPan, 0U);
  }
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class HeadControllerTyped : public ::testing::Test {};
TYPED_TEST_SUITE(HeadControllerTyped, block_testing::Scalars, block_testing::ScalarNames);

/// Trigonometry in Q16.16 is good to ~1e-4 rad; float to a few 1e-7.
template <class S>
double angle_tol() {
  return std::is_same_v<S, block_testing::Q16> ? 2e-3 : (std::is_same_v<S, float> ? 1e-5 : 1e-12);
}

/// The rounding of (prev + step) - prev: none in fixed point (exact sums).
template <class S>
double step_slack() {
  return std::is_same_v<S, block_testing::Q16> ? 0.0 : (std::is_same_v<S, float> ? 2.5e-7 : 1e-15);
}

TYPED_TEST(HeadControllerTyped, OffsetPanAndClampAgreeWithDouble_InEveryScalar) {
  using S = TypeParam;
  HeadController<S> head(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  head.reset({S(0), c<S>(kOffset)});
  const HeadOut<S> level = head.step(looking<S>(0.0));
  EXPECT_NEAR(d(level.pan_tilt_rad[0]), 0.0, angle_tol<S>());
  EXPECT_NEAR(d(level.pan_tilt_rad[1]), kOffset, angle_tol<S>());
  const HeadOut<S> left = head.step(looking<S>(0.5));
  EXPECT_NEAR(d(left.pan_tilt_rad[0]), 0.5, angle_tol<S>());
  EXPECT_EQ(left.limits & io::kLimitHeadPan, 0U);
  HeadController<S> clamped(fast_tiago_head(), kOffset, kNoFilterHz, kDt);
  clamped.reset({S(0), c<S>(kOffset)});
  const HeadOut<S> far = clamped.step(looking<S>(1.4));
  EXPECT_EQ(d(far.pan_tilt_rad[0]), d(c<S>(kTiagoHead.pan_upper_rad)));  // the clamp is exact
  EXPECT_NE(far.limits & io::kLimitHeadPan, 0U);
  EXPECT_NEAR(d(far.pan_unclamped_rad), 1.4, angle_tol<S>());
}

TYPED_TEST(HeadControllerTyped, NoTickMovesMoreThanMaxStep_InEveryScalar) {
  using S = TypeParam;
  HeadController<S> head(kTiagoHead, kOffset, 4.0, kDt);
  head.reset({S(0), S(0)});
  const S max_step = c<S>(kTiagoHead.max_velocity_radps * kDt);
  std::array<S, 2> prev{S(0), S(0)};
  for (int k = 0; k < 400; ++k) {
    // a headset swinging 1 rad left and right every 100 ticks
    const double yaw = (k / 100) % 2 == 0 ? 1.0 : -1.0;
    const HeadOut<S> out = head.step(looking<S>(yaw, 0.1));
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_LE(d(math::abs(out.pan_tilt_rad[i] - prev[i])), d(max_step) + step_slack<S>())
          << "tick " << k;
    }
    prev = out.pan_tilt_rad;
  }
}

}  // namespace
}  // namespace teleop::control
