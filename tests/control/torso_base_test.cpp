#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kR = robots::kRight;
constexpr double kDt = 0.002;

/// TIAGo with the torso press repeating every 0.2 s while held.
const ControlParams kRepeat = [] {
  ControlParams p = profiles::kTiagoParams;
  p.torso_repeat_interval_s = 0.2;
  return p;
}();

template <class L>
void press_right(L& loop, double x, double y) {
  loop.right_pad(x, y, true);
  loop.tick();
  loop.right_pad(0.0, 0.0, false);
  loop.tick();
}

TEST(Torso, ThreeUpPressesThenOneDownMoveTheTargetByExactlyTenCentimetres) {
  Loop<double> loop(0.0);
  loop.run(3);
  press_right(loop, 0.0, 0.9);
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
  press_right(loop, 0.1, 0.8);
  press_right(loop, -0.1, 0.9);
  press_right(loop, 0.0, -0.9);
  EXPECT_EQ(loop.core.torso_target_m(), 0.10);
  // The command follows under the lift's speed limit (0.07 m/s): 0.1 m takes 715 ticks.
  const double step = robots::kTiagoSpec.torso.max_speed_mps * kDt;
  double prev = loop.last.command.torso_lift_m;
  for (int k = 0; k < 800; ++k) {
    const double lift = loop.tick().command.torso_lift_m;
    EXPECT_LE(std::abs(lift - prev), step * (1 + 1e-12));
    prev = lift;
  }
  EXPECT_DOUBLE_EQ(loop.last.command.torso_lift_m, 0.10);
}

TEST(Torso, CommandRampsTickByTickFromThePress) {
  Loop<double> loop(0.0);
  loop.run(3);
  loop.right_pad(0.0, 0.9, true);
  const double step = robots::kTiagoSpec.torso.max_speed_mps * kDt;
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(loop.tick().command.torso_lift_m, k * step, 1e-15) << "tick " << k;
  }
}

TEST(Torso, HoldingAPressDoesNotRepeat) {
  Loop<double> loop(0.0);
  loop.right_pad(0.0, 0.9, true);
  loop.run(2000);
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
}

TEST(Torso, HoldingRepeatsAtTheIntervalWhenRepeatIsOn) {
  Loop<double> loop(kRepeat);
  loop.right_pad(0.0, 0.9, true);
  loop.tick();
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
  loop.run(99);
  EXPECT_EQ(loop.core.torso_target_m(), 0.05);
  loop.tick();  // 100 ticks = 0.2 s after the press
  EXPECT_EQ(loop.core.torso_target_m(), 0.10);
  loop.run(100);
  EXPECT_EQ(loop.core.torso_target_m(), 3 * 0.05);  // anchor + steps * Delta z
}

TEST(Torso, ClampsAtItsLimits) {
  Loop<double> loop(0.0);
  loop.right_pad(0.0, -0.9, true);
  const auto out = loop.tick();
  EXPECT_EQ(loop.core.torso_target_m(), 0.0);
  EXPECT_NE(out.status.limits_hit & io::kLimitTorso, 0U);
  loop.right_pad(0.0, 0.0, false);
  loop.tick();
  for (int k = 0; k < 9; ++k) press_right(loop, 0.0, 0.9);
  EXPECT_EQ(loop.core.torso_target_m(), robots::kTiagoSpec.torso.lift_max_m);
  press_right(loop, 0.0, -0.9);
  EXPECT_EQ(loop.core.torso_target_m(), robots::kTiagoSpec.torso.lift_max_m - 0.05);
}

TEST(RightPad, DiagonalInsideTheMarginDoesNeither) {
  Loop<double> loop(0.0);
  loop.run(3);
  loop.right_pad(0.6, 0.7, true);
  for (int k = 0; k < 100; ++k) {
    const auto out = loop.tick();
    EXPECT_EQ(out.command.base.wz_radps, 0.0);
    EXPECT_EQ(out.command.torso_lift_m, 0.0);
  }
  EXPECT_EQ(loop.core.torso_target_m(), 0.0);
}

TEST(Base, LeftPadRampsToItsMaximumUnderTheAccelerationLimit) {
  Loop<double> loop(0.0);
  loop.run(3);
  loop.left_pad(0.0, 1.0, true);
  const double dv = robots::kTiagoSpec.base.max_accel_mps2 * kDt;
  for (int k = 1; k <= 300; ++k) {
    const auto out = loop.tick();
    EXPECT_NEAR(out.command.base.vx_mps, std::min(0.25, k * dv), 1e-12) << "tick " << k;
    EXPECT_EQ(out.command.base.vy_mps, 0.0);
    EXPECT_EQ(out.command.base.wz_radps, 0.0);
  }
  // Left on the pad is +y (REP-103 left); releasing stops at once.
  loop.left_pad(-1.0, 0.0, true);
  auto out = loop.tick();
  EXPECT_EQ(out.command.base.vx_mps, 0.0);
  EXPECT_NEAR(out.command.base.vy_mps, dv, 1e-15);
  loop.left_pad(0.0, 0.0, false);
  out = loop.tick();
  EXPECT_EQ(out.command.base.vy_mps, 0.0);
}

TEST(Base, Resync_RampsFromRestInsteadOfResumingTheOldSpeed) {
  // GIVEN the base at full speed when the robot side lost the robot and stopped it
  Loop<double> loop(0.0);
  loop.run(3);
  loop.left_pad(0.0, 1.0, true);
  ASSERT_NEAR(loop.run(300).command.base.vx_mps, 0.25, 1e-12);
  // WHEN the robot is back and the core starts over, the pad still pushed
  loop.core.resync();
  const double dv = robots::kTiagoSpec.base.max_accel_mps2 * kDt;
  // THEN the base ramps up from rest under the acceleration limit, as at the first tick
  EXPECT_NEAR(loop.tick().command.base.vx_mps, dv, 1e-12);  // not 0.25: one step from rest
  EXPECT_NEAR(loop.tick().command.base.vx_mps, 2.0 * dv, 1e-12);
}

TEST(Base, ViveLeftPadWithoutClickDoesNotDrive) {
  Loop<double> loop(0.0);
  loop.left_pad(0.0, 1.0, false);
  EXPECT_EQ(loop.run(10).command.base.vx_mps, 0.0);
}

TEST(Base, RightPadLeftTurnsLeft) {
  Loop<double> loop(0.0);
  loop.right_pad(-0.9, 0.0, true);
  const double n = (0.9 - 0.15) / (0.95 - 0.15);
  const double want = 0.5 * (0.5 * n + 0.5 * n * n * n);
  const double dw = robots::kTiagoSpec.base.max_accel_wz_radps2 * kDt;
  for (int k = 1; k <= 400; ++k) {
    EXPECT_NEAR(loop.tick().command.base.wz_radps, std::min(want, k * dw), 1e-12);
  }
  EXPECT_EQ(loop.core.torso_target_m(), 0.0);
}

TEST(Base, SpeedHalvesOnTheTickTheExtensionCrossesDeltaArmAndRecovers) {
  Loop<double> loop(0.0);
  loop.left_pad(0.0, 1.0, true);
  loop.run(300);
  ASSERT_EQ(loop.last.command.base.vx_mps, 0.25);
  loop.click_grip(kR);
  ASSERT_EQ(loop.last.command.base.vx_mps, 0.25);
  int crossed = -1;
  for (int k = 0; k < 2000 && crossed < 0; ++k) {
    loop.move_hand(kR, 0.0, 0.0, -0.0005);  // reach forward
    const auto out = loop.tick();
    if (out.status.arms[kR].extension_m > 0.7) {
      crossed = k;
      EXPECT_TRUE(out.status.damping_active);
      EXPECT_EQ(out.command.base.vx_mps, 0.125);
    } else {
      EXPECT_FALSE(out.status.damping_active);
      EXPECT_EQ(out.command.base.vx_mps, 0.25);
    }
  }
  ASSERT_GE(crossed, 0);
  int fell = -1;
  for (int k = 0; k < 2000 && fell < 0; ++k) {
    loop.move_hand(kR, 0.0, 0.0, 0.0005);  // back
    const auto out = loop.tick();
    if (out.status.arms[kR].extension_m <= 0.7) {
      fell = k;
      EXPECT_FALSE(out.status.damping_active);
      EXPECT_NEAR(out.command.base.vx_mps, 0.125 + 0.001, 1e-15);
    } else {
      EXPECT_EQ(out.command.base.vx_mps, 0.125);
    }
  }
  ASSERT_GE(fell, 0);
  // Recovery under the acceleration limit: 0.125 m/s more at 0.001 per tick.
  for (int k = 2; k <= 125; ++k) {
    EXPECT_NEAR(loop.tick().command.base.vx_mps, 0.125 + k * 0.001, 1e-12);
  }
  EXPECT_NEAR(loop.tick().command.base.vx_mps, 0.25, 1e-12);
}

TEST(Base, TorsoAboveDeltaTorsoDampsTheBase) {
  // TIAGo: delta_torso = 0.12 m on the lift joint (its travel is 0..0.35 m).
  Loop<double> loop(0.0);
  for (int k = 0; k < 3; ++k) press_right(loop, 0.0, 0.9);
  loop.left_pad(0.0, 1.0, true);
  bool damped = false;
  for (int k = 0; k < 3000; ++k) {
    const auto out = loop.tick();
    EXPECT_EQ(out.status.damping_active, loop.core.torso_target_m() > 0.12);
    damped = damped || out.status.damping_active;
  }
  EXPECT_TRUE(damped);
  EXPECT_EQ(loop.last.command.base.vx_mps, 0.125);
}

TEST(Base, DampingFollowsTheTorsoTarget_NotTheRampingCommand) {
  // GIVEN TIAGo at 0.10 m (two steps) driving at full speed, delta_torso = 0.12 m
  Loop<double> loop(0.0);
  for (int k = 0; k < 2; ++k) press_right(loop, 0.0, 0.9);
  loop.left_pad(0.0, 1.0, true);
  loop.run(3000);
  ASSERT_NEAR(loop.last.command.torso_lift_m, 0.10, 1e-12);
  ASSERT_FALSE(loop.last.status.damping_active);
  ASSERT_EQ(loop.last.command.base.vx_mps, 0.25);
  // WHEN a third press raises T_z to 0.15 m: damped on the press's tick, the lift still low
  loop.right_pad(0.0, 0.9, true);
  auto out = loop.tick();
  EXPECT_NEAR(loop.core.torso_target_m(), 0.15, 1e-12);
  EXPECT_LT(out.command.torso_lift_m, 0.12);
  EXPECT_TRUE(out.status.damping_active);
  EXPECT_EQ(out.command.base.vx_mps, 0.125);
  loop.right_pad(0.0, 0.0, false);
  loop.run(3000);
  ASSERT_NEAR(loop.last.command.torso_lift_m, 0.15, 1e-12);
  // AND a down press to 0.10 m releases it at once, the lift still above delta_torso
  loop.right_pad(0.0, -0.9, true);
  out = loop.tick();
  EXPECT_GT(out.command.torso_lift_m, 0.12);
  EXPECT_FALSE(out.status.damping_active);
}

}  // namespace
}  // namespace teleop::control
