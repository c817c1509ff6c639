#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kR = robots::kRight;
constexpr std::size_t kL = robots::kLeft;

/// TIAGo with the dead-man clutch.
const ControlParams kHold = [] {
  ControlParams p = profiles::kTiagoParams;
  p.clutch = ClutchMode::kHold;
  return p;
}();

double max_abs_diff(const std::array<double, 7>& a, const std::array<double, 7>& b) {
  double m = 0.0;
  for (std::size_t j = 0; j < 7; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

/// Moves hand i by (dx, dy, dz) per tick for n ticks (OpenXR frame).
void sweep(Loop<double>& loop, std::size_t i, double dx, double dy, double dz, int n) {
  for (int k = 0; k < n; ++k) {
    loop.move_hand(i, dx, dy, dz);
    loop.tick();
  }
}

TEST(Arm, EngagingProducesNoJointChangeThatTick) {
  Loop<double> loop;
  loop.run(10);
  loop.move_hand(kR, 0.05, -0.02, 0.03);  // wherever the controller is when engaging
  loop.tick();
  const auto before = loop.last.command.arm_q_rad;
  loop.grip(kR, true);
  const auto out = loop.tick();
  EXPECT_TRUE(out.status.arms[kR].engaged);
  EXPECT_EQ(out.command.arm_q_rad, before);
  loop.grip(kR, false);
  const auto next = loop.tick();  // controller still: the target is the engage pose
  EXPECT_LT(max_abs_diff(next.command.arm_q_rad[kR], before[kR]), 1e-9);
}

TEST(Arm, ControllerMotionMovesTheHandByTheSameAmountInTheRobotFrame) {
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kR);
  const auto& chain = loop.core.arm(kR).ik().chain();
  const math::Vec3<double> p0 = chain.fk(loop.last.command.arm_q_rad[kR]).translation;
  // 4 cm up and 3 cm toward the body (OpenXR +y and -x): REP-103 +z and +y.
  sweep(loop, kR, -0.0003, 0.0004, 0.0, 100);
  loop.run(200);
  const math::Vec3<double> p1 = chain.fk(loop.last.command.arm_q_rad[kR]).translation;
  EXPECT_NEAR(p1.x() - p0.x(), 0.0, 2e-3);
  EXPECT_NEAR(p1.y() - p0.y(), 0.03, 2e-3);
  EXPECT_NEAR(p1.z() - p0.z(), 0.04, 2e-3);
}

TEST(Arm, ReEngagingAfterMovingWhilePausedProducesNoJump) {
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kR);
  sweep(loop, kR, -0.0002, 0.0002, 0.0, 100);
  loop.click_grip(kR);  // pause
  ASSERT_FALSE(loop.last.status.arms[kR].engaged);
  const auto held = loop.last.command.arm_q_rad;
  // WHEN the controller travels 0.3 m while paused THEN the arm does not move.
  for (int k = 0; k < 300; ++k) {
    loop.move_hand(kR, -0.001, 0.0, -0.0005);
    EXPECT_EQ(loop.tick().command.arm_q_rad, held);
  }
  // WHEN re-engaging THEN no jump on that tick or after.
  loop.grip(kR, true);
  EXPECT_EQ(loop.tick().command.arm_q_rad, held);
  loop.grip(kR, false);
  for (int k = 0; k < 50; ++k) {
    EXPECT_LT(max_abs_diff(loop.tick().command.arm_q_rad[kR], held[kR]), 1e-9);
  }
}

TEST(Arm, GripperFollowsTheTriggerOnlyWhileEngaged) {
  Loop<double> loop;
  loop.run(5);
  loop.trigger(kR, true);
  EXPECT_FALSE(loop.run(5).command.gripper_closed[kR]);  // paused: ignored
  loop.trigger(kR, false);
  loop.click_grip(kR);
  loop.trigger(kR, true);
  EXPECT_TRUE(loop.tick().command.gripper_closed[kR]);  // engaged: closes
  loop.trigger(kR, false);
  EXPECT_FALSE(loop.tick().command.gripper_closed[kR]);  // release opens
  loop.trigger(kR, true);
  loop.tick();
  loop.click_grip(kR);  // pause while closed
  loop.trigger(kR, false);
  EXPECT_TRUE(loop.run(5).command.gripper_closed[kR]);  // paused: keeps its state
  EXPECT_FALSE(loop.last.command.gripper_closed[kL]);
}

TEST(Arm, MenuBringsTheArmHomeInTheExpectedTimeUnderTheVelocityLimit) {
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kR);
  sweep(loop, kR, -0.001, 0.001, -0.0005, 150);
  const auto start = loop.last.command.arm_q_rad[kR];
  const auto& home = loop.core.arm(kR).home();
  ASSERT_GT(max_abs_diff(start, home), 0.1);
  // Expected: the slowest joint at home_velocity_scale * its max velocity sets the time.
  std::array<double, 7> step{};
  double ratio = 0.0;
  for (std::size_t j = 0; j < 7; ++j) {
    step[j] = robots::kTiagoSpec.arms[kR].joints[j].max_velocity_radps *
              profiles::kTiagoParams.home_velocity_scale * 0.002;
    ratio = std::max(ratio, std::abs(home[j] - start[j]) / step[j]);
  }
  const int expected_ticks = static_cast<int>(std::ceil(ratio));
  loop.in.hands[kR].menu = true;
  auto prev = start;
  int ticks = 0;
  while (loop.last.command.arm_q_rad[kR] != home && ticks < 10000) {
    const auto out = loop.tick();
    loop.in.hands[kR].menu = false;
    ++ticks;
    EXPECT_FALSE(out.status.arms[kR].engaged);
    for (std::size_t j = 0; j < 7; ++j) {
      ASSERT_LE(std::abs(out.command.arm_q_rad[kR][j] - prev[j]), step[j] * (1 + 1e-12));
    }
    prev = out.command.arm_q_rad[kR];
  }
  EXPECT_EQ(ticks, expected_ticks);
  EXPECT_EQ(loop.last.command.arm_q_rad[kR], home);
  EXPECT_FALSE(loop.tick().status.arms[kR].homing);
}

TEST(Arm, HoldModeEngagesOnlyWhileTheGripIsHeld) {
  Loop<double> loop(kHold);
  loop.run(5);
  loop.grip(kR, true);
  EXPECT_TRUE(loop.tick().status.arms[kR].engaged);
  EXPECT_TRUE(loop.run(10).status.arms[kR].engaged);
  loop.grip(kR, false);
  EXPECT_FALSE(loop.tick().status.arms[kR].engaged);
}

TEST(Arm, HoldModeNeedsAReleaseAfterTrackingLoss) {
  Loop<double> loop(kHold);
  loop.run(5);
  loop.grip(kR, true);
  loop.run(5);
  loop.move_hand(kR, 0.0, 0.3, 0.0);  // a 0.3 m jump in one sample
  EXPECT_FALSE(loop.tick().status.arms[kR].engaged);
  EXPECT_FALSE(loop.run(20).status.arms[kR].engaged);  // grip still held: stays paused
  loop.grip(kR, false);
  loop.tick();
  loop.grip(kR, true);
  EXPECT_TRUE(loop.tick().status.arms[kR].engaged);
}

TEST(Arm, APoseJumpIsTrackingLossTheArmHoldsAndNeedsReEngaging) {
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kR);
  sweep(loop, kR, -0.0002, 0.0002, 0.0, 20);
  const auto held = loop.last.command.arm_q_rad;
  loop.move_hand(kR, -0.15, 0.0, 0.0);
  const auto out = loop.tick();
  EXPECT_EQ(out.command.arm_q_rad, held);
  EXPECT_FALSE(out.status.arms[kR].engaged);
  EXPECT_NE(out.status.input_flags & io::kInputTrackingLostRight, 0U);
  sweep(loop, kR, -0.0002, 0.0, 0.0, 20);
  EXPECT_EQ(loop.last.command.arm_q_rad, held);
  EXPECT_EQ(loop.last.status.input_flags & io::kInputTrackingLostRight, 0U);
  loop.click_grip(kR);
  EXPECT_TRUE(loop.last.status.arms[kR].engaged);
}

TEST(Arm, UntrackedControllerPausesTheArm) {
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kL);
  loop.in.hands[kL].pose.tracked = false;
  const auto held = loop.last.command.arm_q_rad;
  loop.move_hand(kL, 0.0, 0.001, 0.0);
  const auto out = loop.tick();
  EXPECT_EQ(out.command.arm_q_rad, held);
  EXPECT_FALSE(out.status.arms[kL].engaged);
  EXPECT_NE(out.status.input_flags & io::kInputTrackingLostLeft, 0U);
}

TEST(Arm, ExtensionAboveDeltaArmRaisesTheWarning) {
  Loop<double> loop;
  loop.run(5);
  const double e0 = loop.last.status.arms[kR].extension_m;
  ASSERT_LT(e0, 0.7);
  loop.click_grip(kR);
  // Reach forward (OpenXR -z) until the warning fires.
  bool warned = false;
  for (int k = 0; k < 1000 && !warned; ++k) {
    loop.move_hand(kR, 0.0, 0.0, -0.0005);
    const auto out = loop.tick();
    warned = out.status.arms[kR].extension_warning;
    EXPECT_EQ(warned, out.status.arms[kR].extension_m > 0.7);
    EXPECT_EQ(warned, (out.status.limits_hit & io::kLimitRightArmExtension) != 0U);
  }
  EXPECT_TRUE(warned);
}

TEST(Arm, ExtensionWarningOnlyWhileEngaged_DampingEitherWay) {
  // GIVEN the right arm reached out past delta_arm
  Loop<double> loop;
  loop.run(5);
  loop.click_grip(kR);
  for (int k = 0; k < 1000 && !loop.last.status.arms[kR].extension_warning; ++k) {
    loop.move_hand(kR, 0.0, 0.0, -0.0005);
    loop.tick();
  }
  ASSERT_TRUE(loop.last.status.arms[kR].extension_warning);
  // WHEN the operator pauses the arm there
  loop.click_grip(kR);
  const auto out = loop.tick();
  // THEN no warning (Algorithm 1 warns while driving), but the extension still damps the
  // base and still counts as the arm at its length limit
  ASSERT_FALSE(out.status.arms[kR].engaged);
  EXPECT_GT(out.status.arms[kR].extension_m, 0.7);
  EXPECT_FALSE(out.status.arms[kR].extension_warning);
  EXPECT_TRUE(out.status.damping_active);
  EXPECT_NE(out.status.limits_hit & io::kLimitRightArmExtension, 0U);
}

}  // namespace
}  // namespace teleop::control
