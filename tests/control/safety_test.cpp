#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool all_finite(const io::Command<double>& c) {
  bool ok = std::isfinite(c.head_pan_tilt_rad[0]) && std::isfinite(c.head_pan_tilt_rad[1]) &&
            std::isfinite(c.torso_lift_m) && std::isfinite(c.base.vx_mps) &&
            std::isfinite(c.base.vy_mps) && std::isfinite(c.base.wz_radps);
  for (const auto& arm : c.arm_q_rad)
    for (const double q : arm) ok = ok && std::isfinite(q);
  return ok;
}

TEST(Safety, StaleInputStopsTheBaseWithinOneTickOfTheTimeout) {
  Loop<double> loop(0.0);
  loop.left_pad(0.0, 1.0, true);
  loop.run(300);
  loop.click_grip(kR);
  const auto last_fresh = loop.last;
  ASSERT_EQ(last_fresh.command.base.vx_mps, 0.25);
  // 50 ticks (100 ms) after the last sample the link is still alive...
  for (int k = 1; k <= 50; ++k) {
    const auto out = loop.tick_stale();
    ASSERT_EQ(out.command.base.vx_mps, 0.25) << "stale tick " << k;
    ASSERT_EQ(out.status.input_flags & io::kInputLost, 0U);
  }
  // ...and on the next one (102 ms) the base stops; arms, head and torso hold.
  const auto out = loop.tick_stale();
  EXPECT_EQ(out.command.base.vx_mps, 0.0);
  EXPECT_EQ(out.command.base.vy_mps, 0.0);
  EXPECT_EQ(out.command.base.wz_radps, 0.0);
  EXPECT_NE(out.status.input_flags & io::kInputLost, 0U);
  EXPECT_EQ(out.command.arm_q_rad, last_fresh.command.arm_q_rad);
  EXPECT_EQ(out.command.torso_lift_m, last_fresh.command.torso_lift_m);
  EXPECT_FALSE(out.status.arms[kR].engaged);
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(loop.tick_stale().command.base.vx_mps, 0.0);
  }
  // The link comes back: flag clears, the base ramps again, the arm needs re-engaging.
  const auto back = loop.tick();
  EXPECT_EQ(back.status.input_flags & io::kInputLost, 0U);
  EXPECT_NEAR(back.command.base.vx_mps, 0.001, 1e-15);
  EXPECT_FALSE(back.status.arms[kR].engaged);
}

TEST(Safety, LinkLostMidTorsoRamp_TheLiftHoldsAndDoesNotResumeOnReconnection) {
  Loop<double> loop(0.0);
  loop.run(3);
  loop.right_pad(0.0, 1.0, true);  // one torso press up: a 0.05 m ramp of ~0.36 s
  loop.tick();
  loop.right_pad(0.0, 0.0, false);
  loop.run(20);
  for (int k = 0; k < 50; ++k) loop.tick_stale();
  const double at_loss = loop.tick_stale().command.torso_lift_m;  // the 51st: link lost
  ASSERT_GT(at_loss, 0.0);
  ASSERT_LT(at_loss, 0.05);
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(loop.tick_stale().command.torso_lift_m, at_loss) << "lost tick " << k;
  }
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(loop.tick().command.torso_lift_m, at_loss) << "tick " << k << " after reconnection";
  }
  EXPECT_EQ(loop.core.torso_target_m(), at_loss);
}

TEST(Safety, AHandMovedDuringALinkLoss_IsNotATrackingLossOnReconnection) {
  Loop<double> loop(0.0);
  loop.run(5);
  for (int k = 0; k < 60; ++k) loop.tick_stale();  // the link is lost
  loop.move_hand(kR, 0.0, 0.0, -0.4);              // the operator stepped forward meanwhile
  loop.move_hand(kL, 0.3, 0.0, 0.0);
  const auto back = loop.tick();
  EXPECT_EQ(back.status.input_flags & (io::kInputTrackingLostLeft | io::kInputTrackingLostRight),
            0U);
  EXPECT_EQ(back.status.input_flags & io::kInputLost, 0U);
  loop.click_grip(kR);  // and the arm engages on the first press
  EXPECT_TRUE(loop.last.status.arms[kR].engaged);
}

TEST(Safety, InvalidHandPoseHoldsThatArmAndRaisesItsFlag) {
  for (int field = 0; field < 7; ++field) {
    Loop<double> loop(0.0);
    loop.run(3);
    loop.click_grip(kL);
    loop.click_grip(kR);
    const auto held = loop.last.command;
    auto& pose = loop.in.hands[kL].pose.pose;
    if (field < 3) {
      // NOLINTNEXTLINE(bugprone-narrowing-conversions): clang-tidy 14 false positive on infinity
      pose.position_m[static_cast<std::size_t>(field)] = field == 1 ? kInf : kNaN;
    } else {
      pose.orientation_wxyz[static_cast<std::size_t>(field - 3)] = field == 6 ? 0.5 : kNaN;
    }
    loop.move_hand(kR, 0.0, 0.001, 0.0);
    const auto out = loop.tick();
    EXPECT_TRUE(all_finite(out.command)) << "field " << field;
    EXPECT_EQ(out.command.arm_q_rad[kL], held.arm_q_rad[kL]) << "field " << field;
    EXPECT_NE(out.status.input_flags & io::kInputInvalidLeft, 0U) << "field " << field;
    EXPECT_EQ(out.status.input_flags & io::kInputInvalidRight, 0U) << "field " << field;
    EXPECT_FALSE(out.status.arms[kL].engaged);
    EXPECT_TRUE(out.status.arms[kR].engaged);  // the other arm carries on
  }
}

TEST(Safety, InvalidPadValueHoldsTheBaseThenStopsItAfterTheTimeout) {
  Loop<double> loop(0.0);
  loop.left_pad(0.0, 1.0, true);
  loop.run(100);
  const double v = loop.last.command.base.vx_mps;
  const double lift = loop.last.command.torso_lift_m;
  loop.in.hands[kL].pad[1] = kNaN;
  for (int k = 1; k <= 50; ++k) {
    const auto out = loop.tick();
    ASSERT_EQ(out.command.base.vx_mps, v);
    ASSERT_EQ(out.command.torso_lift_m, lift);
    ASSERT_NE(out.status.input_flags & io::kInputInvalidPads, 0U);
  }
  EXPECT_EQ(loop.tick().command.base.vx_mps, 0.0);
}

TEST(Safety, InvalidTriggerOrGripKeepsTheButtonState) {
  Loop<double> loop(0.0);
  loop.run(3);
  loop.click_grip(kR);
  loop.trigger(kR, true);
  loop.tick();
  loop.in.hands[kR].trigger = kNaN;
  loop.in.hands[kR].grip = kInf;
  const auto out = loop.run(5);
  EXPECT_TRUE(out.command.gripper_closed[kR]);
  EXPECT_TRUE(out.status.arms[kR].engaged);
  EXPECT_NE(out.status.input_flags & io::kInputInvalidPads, 0U);
}

TEST(Safety, StartingNeverMovesAnything) {
  Loop<double> loop(0.2);
  loop.state.arm_q_rad[kL][3] = 1.0;
  const auto out = loop.tick();
  EXPECT_EQ(out.command.arm_q_rad, loop.state.arm_q_rad);
  EXPECT_EQ(out.command.torso_lift_m, 0.2);
  EXPECT_EQ(out.command.base.vx_mps, 0.0);
}

TEST(Status, CountdownWhenTheTaskHasATimeLimit) {
  Loop<double> loop(0.0, CoreConfig{300.0});
  EXPECT_TRUE(loop.tick().status.has_time_limit);
  EXPECT_DOUBLE_EQ(loop.last.status.remaining_s, 300.0);
  loop.run(499);
  EXPECT_DOUBLE_EQ(loop.tick().status.remaining_s, 299.0);
  Loop<double> none(0.0);
  EXPECT_FALSE(none.tick().status.has_time_limit);
}

TEST(Status, MiniMapWithoutAScanSaysSo_NotClearAndNotZeroMetres) {
  // GIVEN a robot state with no rays in the scan THEN the distance is unknown: -1 with
  // kNoScan, so neither the GUI shows "clear" nor the measures count a contact.
  Loop<double> loop(0.0);
  loop.state.scan = {};
  loop.state.scan.range_max_m = 10.0;
  auto out = loop.tick();
  EXPECT_EQ(out.status.minimap.proximity, io::Proximity::kNoScan);
  EXPECT_EQ(out.status.minimap.min_distance_m, -1.0);
  EXPECT_EQ(out.record.min_obstacle_m, -1.0);
  EXPECT_EQ(out.status.minimap.count, 0);
  // Nor is a scan whose range is not positive (never filled in by the HAL).
  loop.state.scan.count = 360;
  loop.state.scan.range_max_m = 0.0;
  loop.state.scan.sequence = 1;
  out = loop.tick();
  EXPECT_EQ(out.status.minimap.proximity, io::Proximity::kNoScan);
}

TEST(Status, MiniMapKeepsTheNearestReturnPerSectorAndTurnsRedUnderTenCentimetres) {
  Loop<double> loop(0.0);
  auto& scan = loop.state.scan;
  scan.count = 360;
  scan.angle_min_rad = -3.14159265358979323846;
  scan.angle_increment_rad = 2.0 * 3.14159265358979323846 / 360.0;
  scan.range_max_m = 10.0;
  for (auto& r : scan.ranges_m) r = 20.0;  // no return
  scan.ranges_m[182] = 1.5;                // ahead (+2 deg)
  scan.ranges_m[183] = 1.2;                // same 5 deg sector (+3 deg): nearer, wins
  scan.ranges_m[272] = 2.0;                // left (+92 deg)
  scan.sequence = 1;
  auto out = loop.tick();
  const auto& mm = out.status.minimap;
  ASSERT_EQ(mm.count, 2);
  const double a3 = 3.0 * scan.angle_increment_rad;
  const double a92 = 92.0 * scan.angle_increment_rad;
  EXPECT_NEAR(mm.points_m[0][0], 1.2 * std::cos(a3), 1e-12);
  EXPECT_NEAR(mm.points_m[0][1], 1.2 * std::sin(a3), 1e-12);
  EXPECT_NEAR(mm.points_m[1][0], 2.0 * std::cos(a92), 1e-12);
  EXPECT_NEAR(mm.points_m[1][1], 2.0 * std::sin(a92), 1e-12);
  const double r_fp = robots::kTiagoSpec.base.footprint_radius_m;
  EXPECT_NEAR(mm.min_distance_m, 1.2 - r_fp, 1e-15);
  EXPECT_EQ(mm.proximity, io::Proximity::kClear);
  scan.ranges_m[90] = r_fp + 0.09;  // behind, 9 cm from the footprint
  scan.sequence = 2;
  out = loop.tick();
  EXPECT_EQ(out.status.minimap.proximity, io::Proximity::kRed);
  EXPECT_NEAR(out.record.min_obstacle_m, 0.09, 1e-12);
}

}  // namespace
}  // namespace teleop::control
