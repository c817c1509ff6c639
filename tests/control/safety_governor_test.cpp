// The safety governor through the whole core (docs/safety.md): the e-stop (gesture, packet,
// release, confirmation), each clause of the link watchdog's guarantee, and the LiDAR guard
// with and without a scan.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;
const double kDv = robots::kTiagoSpec.base.max_accel_mps2 / 500.0;  // 0.001 m/s per tick
constexpr int kHoldTicks = 100;                                     // 0.2 s at 500 Hz
constexpr int kConfirmTicks = 500;                                  // 1 s

/// A loop driving the base at full speed with the right arm engaged and following a hand
/// that moves every tick.
struct Driving {
  Loop<double> loop{0.1};
  Driving() {
    loop.left_pad(0.0, 1.0, true);
    loop.click_grip(kR);
    for (int k = 0; k < 300; ++k) {
      loop.move_hand(kR, 0.0, 0.0, -0.0002);
      loop.tick();
    }
  }
  void both_menus(bool on) {
    loop.in.hands[kL].menu = on;
    loop.in.hands[kR].menu = on;
  }
  void both_triggers(bool on) {
    loop.trigger(kL, on);
    loop.trigger(kR, on);
  }
};

/// Largest joint difference between two arm commands [rad].
double max_diff(const io::Command<double>& a, const io::Command<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < io::kArmJoints; ++j)
      m = std::max(m, std::abs(a.arm_q_rad[i][j] - b.arm_q_rad[i][j]));
  return m;
}

/// The operator keeps going: the hand moves, the head turns, the right pad asks the torso up.
void keep_operating(Loop<double>& loop, int k) {
  loop.move_hand(kR, 0.0, 0.0, -0.0002);
  const double yaw = 0.001 * k;
  loop.in.head.pose.orientation_wxyz = {std::cos(yaw / 2.0), 0.0, std::sin(yaw / 2.0), 0.0};
  loop.right_pad(0.0, (k / 50) % 2 == 0 ? 1.0 : 0.0, (k / 50) % 2 == 0);
}

TEST(Estop, BothViveMenusHeld_LatchOnTheHoldTick_AndEverythingHolds) {
  Driving d;
  ASSERT_EQ(d.loop.last.command.base.vx_mps, 0.25);
  ASSERT_TRUE(d.loop.last.status.arms[kR].engaged);
  d.both_menus(true);
  for (int k = 1; k < kHoldTicks; ++k) {
    ASSERT_EQ(d.loop.tick().status.estop, io::EstopState::kClear) << "tick " << k;
  }
  const auto latched = d.loop.tick();
  EXPECT_EQ(latched.status.estop, io::EstopState::kLatched);
  EXPECT_NE(latched.status.input_flags & io::kInputEstop, 0U);
  EXPECT_FALSE(latched.status.arms[kL].engaged);
  EXPECT_FALSE(latched.status.arms[kR].engaged);
  EXPECT_FALSE(latched.status.arms[kR].homing);  // the menu presses' homing stops too
  // THEN over the next second: the base brakes at its deceleration limit to zero, nothing
  // else moves whatever the operator does.
  double vx = latched.command.base.vx_mps;
  for (int k = 1; k <= 500; ++k) {
    keep_operating(d.loop, k);
    const auto out = d.loop.tick();
    ASSERT_EQ(out.command.arm_q_rad, latched.command.arm_q_rad) << "tick " << k;
    ASSERT_EQ(out.command.head_pan_tilt_rad, latched.command.head_pan_tilt_rad) << "tick " << k;
    ASSERT_EQ(out.command.torso_lift_m, latched.command.torso_lift_m) << "tick " << k;
    ASSERT_EQ(out.command.gripper_closed, latched.command.gripper_closed) << "tick " << k;
    ASSERT_NEAR(out.command.base.vx_mps, std::max(0.0, vx - kDv), 1e-15) << "tick " << k;
    vx = out.command.base.vx_mps;
  }
  EXPECT_EQ(vx, 0.0);
}

TEST(Estop, ReleasedStaysStoppedUntilBothTriggersAreHeldForOneSecond_ThenArmsNeedReengaging) {
  Driving d;
  d.both_menus(true);
  d.loop.run(kHoldTicks);
  d.both_menus(false);
  const auto released = d.loop.tick();
  EXPECT_EQ(released.status.estop, io::EstopState::kReleased);
  for (int k = 1; k < 1000; ++k) {
    keep_operating(d.loop, k);
    ASSERT_EQ(d.loop.tick().status.estop, io::EstopState::kReleased) << "tick " << k;
  }
  d.loop.right_pad(0.0, 0.0, false);
  const auto before = d.loop.tick();
  d.both_triggers(true);
  for (int k = 1; k < kConfirmTicks; ++k) {
    ASSERT_EQ(d.loop.tick().status.estop, io::EstopState::kReleased) << "tick " << k;
  }
  const auto cleared = d.loop.tick();
  EXPECT_EQ(cleared.status.estop, io::EstopState::kClear);
  EXPECT_EQ(cleared.status.input_flags & io::kInputEstop, 0U);
  EXPECT_NEAR(cleared.command.base.vx_mps, kDv, 1e-15);  // the base ramps again from zero
  d.both_triggers(false);
  // The arms stay where they are while the hand moves, until the grip engages again.
  for (int k = 0; k < 200; ++k) {
    d.loop.move_hand(kR, 0.0, 0.0, -0.0002);
    const auto out = d.loop.tick();
    ASSERT_EQ(out.command.arm_q_rad, before.command.arm_q_rad) << "tick " << k;
    ASSERT_FALSE(out.status.arms[kR].engaged);
  }
  d.loop.click_grip(kR);
  EXPECT_TRUE(d.loop.last.status.arms[kR].engaged);
  EXPECT_LT(max_diff(d.loop.last.command, before.command), 1e-9);  // engaging moves nothing
}

TEST(Estop, ThePacketLatchesOnItsFirstTick) {
  Driving d;
  d.loop.in.estop = true;
  const auto out = d.loop.tick();
  EXPECT_EQ(out.status.estop, io::EstopState::kLatched);
  EXPECT_NEAR(out.command.base.vx_mps, 0.25 - kDv, 1e-15);
  EXPECT_FALSE(out.status.arms[kR].engaged);
  d.loop.in.estop = false;
  EXPECT_EQ(d.loop.tick().status.estop, io::EstopState::kReleased);
}

TEST(Estop, QuestBothStickClicksHeld_Latch) {
  Loop<double> loop(0.0, {}, io::InputDevice::kQuest3);
  loop.run(3);
  loop.in.hands[kL].pad_pressed = true;
  loop.in.hands[kR].pad_pressed = true;
  for (int k = 1; k < kHoldTicks; ++k) {
    ASSERT_EQ(loop.tick().status.estop, io::EstopState::kClear) << "tick " << k;
  }
  EXPECT_EQ(loop.tick().status.estop, io::EstopState::kLatched);
}

TEST(Estop, OneMenuHeldForLong_OnlyHomesThatArm) {
  Loop<double> loop(0.0);
  loop.in.hands[kL].menu = true;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(loop.tick().status.estop, io::EstopState::kClear) << "tick " << k;
  }
}

// ---- the link watchdog's guarantee, clause by clause (safety_test.cpp has the timing) ----

TEST(WatchdogGuarantee, LinkLost_HeadHoldsWhileTheHeadsetTurns) {
  Driving d;
  for (int k = 0; k < 50; ++k) d.loop.tick_stale();
  const auto lost = d.loop.tick_stale();
  ASSERT_NE(lost.status.input_flags & io::kInputLost, 0U);  // the GUI shows the link lost
  for (int k = 1; k <= 300; ++k) {
    keep_operating(d.loop, k);  // the stale sample changes, its sequence does not
    const auto out = d.loop.tick_stale();
    ASSERT_EQ(out.command.head_pan_tilt_rad, lost.command.head_pan_tilt_rad) << "tick " << k;
    ASSERT_EQ(out.command.arm_q_rad, lost.command.arm_q_rad) << "tick " << k;
    ASSERT_EQ(out.command.base.vx_mps, 0.0) << "tick " << k;
    ASSERT_NE(out.status.input_flags & io::kInputLost, 0U) << "tick " << k;
  }
}

TEST(WatchdogGuarantee, AfterReconnection_NoArmMovesUntilItIsReengaged) {
  Driving d;
  for (int k = 0; k < 100; ++k) d.loop.tick_stale();
  const auto lost = d.loop.last;
  d.loop.right_pad(0.0, 0.0, false);
  for (int k = 0; k < 500; ++k) {  // back, the operator's hand keeps moving
    d.loop.move_hand(kR, 0.0, 0.0, -0.0002);
    const auto out = d.loop.tick();
    ASSERT_EQ(out.command.arm_q_rad, lost.command.arm_q_rad) << "tick " << k;
    ASSERT_FALSE(out.status.arms[kR].engaged);
    ASSERT_EQ(out.command.torso_lift_m, lost.command.torso_lift_m);
  }
  d.loop.click_grip(kR);
  EXPECT_LT(max_diff(d.loop.last.command, lost.command), 1e-9);
  for (int k = 0; k < 50; ++k) {
    d.loop.move_hand(kR, 0.0, 0.0, -0.0005);
    d.loop.tick();
  }
  EXPECT_GT(max_diff(d.loop.last.command, lost.command), 1e-3);  // following again
}

// ---- the LiDAR guard in the core -----------------------------------------------------------

/// The fixture's clear scan with a straight wall whose nearest point is `dist_m` from the
/// base centre along `normal_rad`.
void add_wall(io::RangeScan<double>& scan, double normal_rad, double dist_m) {
  for (std::size_t k = 0; k < scan.count; ++k) {
    const double a = scan.angle_min_rad + static_cast<double>(k) * scan.angle_increment_rad;
    const double c = std::cos(a - normal_rad);
    if (c > 1e-3) scan.ranges_m[k] = std::min(scan.ranges_m[k], dist_m / c);
  }
  ++scan.sequence;
}

TEST(GuardInCore, WallAheadInsideTheGuardDistance_ForwardStops_BackingAwayDoesNot) {
  Loop<double> loop(0.0);
  const double r = robots::kTiagoSpec.base.footprint_radius_m;
  add_wall(loop.state.scan, 0.0, r + loop.core.params().guard_distance_m - 0.01);
  loop.left_pad(0.0, 1.0, true);
  const auto fwd = loop.run(300);
  EXPECT_LE(fwd.command.base.vx_mps, 1e-4);
  EXPECT_LT(std::hypot(fwd.command.base.vx_mps, fwd.command.base.vy_mps), 0.01);
  EXPECT_TRUE(fwd.status.guard_active);
  EXPECT_NE(fwd.status.limits_hit & io::kLimitBaseGuard, 0U);
  loop.left_pad(0.0, -1.0, true);
  const auto back = loop.run(300);
  EXPECT_EQ(back.command.base.vx_mps, -0.25);
  EXPECT_FALSE(back.status.guard_active);
}

TEST(GuardInCore, NoScan_NoTranslation_ButTheBaseMayTurn) {
  Loop<double> loop(0.0);
  loop.state.scan = {};
  loop.state.scan.range_max_m = 10.0;
  loop.left_pad(-1.0, 1.0, true);
  loop.right_pad(-1.0, 0.0, true);
  const auto out = loop.run(300);
  EXPECT_EQ(out.command.base.vx_mps, 0.0);
  EXPECT_EQ(out.command.base.vy_mps, 0.0);
  EXPECT_EQ(out.command.base.wz_radps, 0.5);
  EXPECT_TRUE(out.status.guard_active);
  EXPECT_EQ(out.status.minimap.proximity, io::Proximity::kNoScan);
}

TEST(GuardInCore, ZeroGuardDistance_DrivesWithoutAScan) {
  ControlParams p = profiles::kTiagoParams;
  p.guard_distance_m = 0.0;
  Loop<double> loop(p);
  loop.state.scan = {};
  loop.left_pad(0.0, 1.0, true);
  EXPECT_EQ(loop.run(300).command.base.vx_mps, 0.25);
}

TEST(GuardInCore, TheGuardActsOnTheOdometryBeforeTheNextScan) {
  // GIVEN a wall 0.1 m outside the guard distance and a scan that does not refresh
  Loop<double> loop(0.0);
  const double r = robots::kTiagoSpec.base.footprint_radius_m;
  const double g = loop.core.params().guard_distance_m;
  add_wall(loop.state.scan, 0.0, r + g + 0.1);
  loop.left_pad(0.0, 1.0, true);
  // WHEN the base drives at it (the fixture's plant does not move the base: integrate here)
  double x = 0.0;
  for (int k = 0; k < 2000; ++k) {
    loop.state.base.x_m = x;
    x += loop.tick().command.base.vx_mps / 500.0;
  }
  // THEN it stops at the guard distance, passing it by at most one tick's travel
  EXPECT_GT(x, 0.1);
  EXPECT_LE(x, 0.1 + 0.25 / 500.0);
}

}  // namespace
}  // namespace teleop::control
