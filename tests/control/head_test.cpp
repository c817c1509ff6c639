#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Sets the headset to a yaw (left positive) about the OpenXR up axis.
void set_head_yaw(io::OperatorInput<double>& in, double yaw_rad) {
  in.head.pose.orientation_wxyz = {std::cos(yaw_rad / 2), 0.0, std::sin(yaw_rad / 2), 0.0};
}

TEST(Head, LevelHeadsetLooksDownByTheOffset) {
  // GIVEN a level headset WHEN the loop has settled THEN tilt = theta_offset = 30 deg down.
  Loop<double> loop;
  const auto out = loop.run(200);
  EXPECT_NEAR(out.command.head_pan_tilt_rad[0], 0.0, 1e-12);
  EXPECT_NEAR(out.command.head_pan_tilt_rad[1], 30.0 * kDeg, 1e-12);
  EXPECT_EQ(out.status.limits_hit & (io::kLimitHeadPan | io::kLimitHeadTilt), 0U);
}

TEST(Head, CommandRampsUnderTheHeadVelocityLimit) {
  Loop<double> loop;
  double prev = 0.0;
  const double max_step = robots::kTiagoSpec.head.max_velocity_radps / 500.0;
  for (int k = 0; k < 100; ++k) {
    const double tilt = loop.tick().command.head_pan_tilt_rad[1];
    EXPECT_LE(tilt - prev, max_step + 1e-15);
    prev = tilt;
  }
}

TEST(Head, FilterFollowsTheFirstOrderLaw) {
  // GIVEN a settled head WHEN the headset yaws by 5 deg THEN the pan after k ticks is
  // 5 deg * (1 - (1 - alpha)^k) with alpha = 1 - exp(-2 pi f_c dt), and tilt stays 30 deg
  // (slerp between Ry(30) and Rz(5) Ry(30) stays on Rz(s) Ry(30)). The tolerance is the
  // filter's own: below 3.6 deg of remaining angle math::slerp switches to normalised lerp,
  // which differs from slerp by O(angle^3) per tick.
  Loop<double> loop;
  loop.run(300);
  const double alpha = math::low_pass_alpha(profiles::kTiagoParams.head_filter_cutoff_hz, 0.002);
  const double yaw = 5.0 * kDeg;
  set_head_yaw(loop.in, yaw);
  for (int k = 1; k <= 200; ++k) {
    const auto out = loop.tick();
    const double want = yaw * (1.0 - std::pow(1.0 - alpha, k));
    ASSERT_NEAR(out.command.head_pan_tilt_rad[0], want, 5e-6) << "tick " << k;
    ASSERT_NEAR(out.command.head_pan_tilt_rad[1], 30.0 * kDeg, 1e-9) << "tick " << k;
  }
}

TEST(Head, PanClampsAtItsLimitAndRaisesTheFlag) {
  Loop<double> loop;
  set_head_yaw(loop.in, 100.0 * kDeg);
  const auto out = loop.run(600);
  EXPECT_DOUBLE_EQ(out.command.head_pan_tilt_rad[0], robots::kTiagoSpec.head.pan_upper_rad);
  EXPECT_NE(out.status.limits_hit & io::kLimitHeadPan, 0U);
}

TEST(Head, TiltClampsWhenLookingFarDown) {
  Loop<double> loop;
  // Pitch down 60 deg about OpenXR x (negative = down), plus the 30 deg offset = 90 deg.
  const double a = -60.0 * kDeg;
  loop.in.head.pose.orientation_wxyz = {std::cos(a / 2), std::sin(a / 2), 0.0, 0.0};
  const auto out = loop.run(600);
  EXPECT_DOUBLE_EQ(out.command.head_pan_tilt_rad[1], robots::kTiagoSpec.head.tilt_upper_rad);
  EXPECT_NE(out.status.limits_hit & io::kLimitHeadTilt, 0U);
}

TEST(Head, InvalidHeadsetHoldsTheHeadAndRaisesTheFlag) {
  Loop<double> loop;
  const auto settled = loop.run(200);
  set_head_yaw(loop.in, 20.0 * kDeg);
  loop.in.head.pose.orientation_wxyz[0] = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 10; ++k) {
    const auto out = loop.tick();
    EXPECT_EQ(out.command.head_pan_tilt_rad, settled.command.head_pan_tilt_rad);
    EXPECT_NE(out.status.input_flags & io::kInputInvalidHead, 0U);
  }
  loop.in.head.pose.orientation_wxyz = {0.5, 0.5, 0.5, 0.5};
  loop.in.head.pose.orientation_wxyz[0] = 0.9;  // non-unit
  const auto out = loop.tick();
  EXPECT_EQ(out.command.head_pan_tilt_rad, settled.command.head_pan_tilt_rad);
  EXPECT_NE(out.status.input_flags & io::kInputInvalidHead, 0U);
}

TEST(Head, UntrackedHeadsetHolds) {
  Loop<double> loop;
  const auto settled = loop.run(200);
  loop.in.head.tracked = false;
  set_head_yaw(loop.in, 20.0 * kDeg);
  const auto out = loop.run(5);
  EXPECT_EQ(out.command.head_pan_tilt_rad, settled.command.head_pan_tilt_rad);
  EXPECT_NE(out.status.input_flags & io::kInputTrackingLostHead, 0U);
}

}  // namespace
}  // namespace teleop::control
