#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;

/// TIAGo with the head-pan assist: the base turns when the head pan is at its limit.
const ControlParams kPanAssist = [] {
  ControlParams p = profiles::kTiagoParams;
  p.assist.base_yaw_at_head_pan_limit = true;
  return p;
}();

TEST(Quest3, ThumbstickDrivesTorsoWithoutAClick) {
  Loop<double> loop(0.0, {}, io::InputDevice::kQuest3);
  loop.run(3);
  loop.right_pad(0.0, 0.8, false);  // no click on a thumbstick
  loop.tick();
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
  loop.right_pad(0.0, 0.5, false);  // inside the hysteresis band: still the same press
  loop.run(10);
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
  loop.right_pad(0.0, 0.3, false);  // released
  loop.tick();
  loop.right_pad(0.0, 0.8, false);
  loop.tick();
  EXPECT_EQ(loop.core.torso_target_m(), 0.10);
}

TEST(Quest3, LeftThumbstickDrivesTheBase) {
  Loop<double> loop(0.0, {}, io::InputDevice::kQuest3);
  loop.left_pad(0.0, 1.0, false);
  EXPECT_NEAR(loop.tick().command.base.vx_mps, 0.001, 1e-15);
  loop.left_pad(0.0, 0.1, false);  // inside the dead zone
  EXPECT_EQ(loop.tick().command.base.vx_mps, 0.0);
}

TEST(Quest3, AnalogGripTogglesWithHysteresis) {
  Loop<double> loop(0.0, {}, io::InputDevice::kQuest3);
  loop.run(3);
  const std::array<double, 6> grip{0.7, 0.5, 0.3, 0.55, 0.7, 0.2};
  const std::array<bool, 6> engaged{true, true, true, true, false, false};
  for (std::size_t k = 0; k < grip.size(); ++k) {
    loop.in.hands[kL].grip = grip[k];
    EXPECT_EQ(loop.tick().status.arms[kL].engaged, engaged[k]) << "sample " << k;
  }
}

TEST(Quest3, AnalogTriggerClosesAboveItsThreshold) {
  Loop<double> loop(0.0, {}, io::InputDevice::kQuest3);
  loop.run(3);
  loop.in.hands[kR].grip = 1.0;
  loop.tick();
  loop.in.hands[kR].trigger = 0.55;
  EXPECT_FALSE(loop.tick().command.gripper_closed[kR]);
  loop.in.hands[kR].trigger = 0.65;
  EXPECT_TRUE(loop.tick().command.gripper_closed[kR]);
  loop.in.hands[kR].trigger = 0.45;
  EXPECT_TRUE(loop.tick().command.gripper_closed[kR]);
  loop.in.hands[kR].trigger = 0.35;
  EXPECT_FALSE(loop.tick().command.gripper_closed[kR]);
}

double yaw_rate_after_looking_far_left(const ControlParams& params) {
  Loop<double> loop(params);
  const double yaw = 90.0 * 3.14159265358979323846 / 180.0;
  loop.in.head.pose.orientation_wxyz = {std::cos(yaw / 2), 0.0, std::sin(yaw / 2), 0.0};
  return loop.run(1000).command.base.wz_radps;
}

TEST(Assist, BaseTurnsTowardTheGazeWhenHeadPanIsAtItsLimit) {
  EXPECT_EQ(yaw_rate_after_looking_far_left(profiles::kTiagoParams), 0.0);  // off by default
  // gain 1/s x (90 deg - pan limit), inside the base limits.
  const double beyond =
      90.0 * 3.14159265358979323846 / 180.0 - robots::kTiagoSpec.head.pan_upper_rad;
  EXPECT_NEAR(yaw_rate_after_looking_far_left(kPanAssist), beyond, 1e-6);
}

}  // namespace
}  // namespace teleop::control
