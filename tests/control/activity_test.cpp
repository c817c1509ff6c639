// active_flags(): each component's definition of "active", at and around its threshold.

#include "firmware/control/activity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace teleop::control {
namespace {

using Cmd = io::Command<double>;
constexpr double kPeriodS = 0.002;  // 500 Hz

ActivityThresholds<double> thresholds() {
  return make_activity_thresholds(ActivityParams<double>{}, kPeriodS);
}

std::uint32_t flags(const Cmd& prev, const Cmd& cur, std::array<bool, 2> engaged = {false, false},
                    double torso_measured_m = 0.0) {
  return active_flags(prev, cur, engaged, torso_measured_m, thresholds());
}

TEST(ActivityThresholds, ScaleRatesByPeriod) {
  const auto t = thresholds();
  EXPECT_DOUBLE_EQ(t.head_step_rad, 0.05 * kPeriodS);
  EXPECT_DOUBLE_EQ(t.torso_step_m, 0.001 * kPeriodS);
  EXPECT_DOUBLE_EQ(t.torso_tracking_m, 0.002);
  EXPECT_DOUBLE_EQ(t.arm_step_rad, 0.05 * kPeriodS);
  EXPECT_DOUBLE_EQ(t.base_speed_sq_m2ps2, 0.005 * 0.005);
  EXPECT_DOUBLE_EQ(t.base_yaw_rate_radps, 0.01);
}

TEST(Activity, NothingActive_WhenCommandUnchanged) {
  Cmd c;
  c.head_pan_tilt_rad = {0.3, -0.2};
  c.arm_q_rad[0] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  c.torso_lift_m = 0.1;
  EXPECT_EQ(flags(c, c, {true, true}, 0.1), 0U);
}

TEST(Activity, Head_WhenPanOrTiltStepsAboveThreshold) {
  const double eps = thresholds().head_step_rad;
  Cmd prev;
  Cmd pan = prev;
  pan.head_pan_tilt_rad[0] = 1.5 * eps;
  Cmd tilt = prev;
  tilt.head_pan_tilt_rad[1] = -1.5 * eps;
  Cmd below = prev;
  below.head_pan_tilt_rad = {0.5 * eps, -0.5 * eps};
  EXPECT_EQ(flags(prev, pan), io::kActiveHead);
  EXPECT_EQ(flags(prev, tilt), io::kActiveHead);
  EXPECT_EQ(flags(prev, below), 0U);
}

TEST(Activity, Torso_WhenTargetStepsOrStillTravelling) {
  Cmd prev;
  prev.torso_lift_m = 0.10;
  Cmd step = prev;
  step.torso_lift_m = 0.15;
  // Target stepped this tick.
  EXPECT_EQ(flags(prev, step, {false, false}, 0.10), io::kActiveTorso);
  // Target held, but the lift is 1 cm short of it: still travelling.
  EXPECT_EQ(flags(step, step, {false, false}, 0.14), io::kActiveTorso);
  // Target held and reached within the 2 mm tracking tolerance.
  EXPECT_EQ(flags(step, step, {false, false}, 0.149), 0U);
}

TEST(Activity, Arm_OnlyWhenEngagedAndJointMoves) {
  const double eps = thresholds().arm_step_rad;
  Cmd prev;
  Cmd moved = prev;
  moved.arm_q_rad[1][6] = 2.0 * eps;  // right wrist
  EXPECT_EQ(flags(prev, moved, {false, true}), io::kActiveRightArm);
  EXPECT_EQ(flags(prev, moved, {true, false}), 0U) << "paused arm (e.g. homing) is not active";
  Cmd left = prev;
  left.arm_q_rad[0][0] = -2.0 * eps;
  EXPECT_EQ(flags(prev, left, {true, true}), io::kActiveLeftArm);
  Cmd tiny = prev;
  tiny.arm_q_rad[0][3] = 0.5 * eps;
  EXPECT_EQ(flags(prev, tiny, {true, true}), 0U);
}

TEST(Activity, Arm_WhenEngagedGripperToggles) {
  Cmd prev;
  Cmd closed = prev;
  closed.gripper_closed[0] = true;
  EXPECT_EQ(flags(prev, closed, {true, false}), io::kActiveLeftArm);
  EXPECT_EQ(flags(prev, closed, {false, false}), 0U);
}

TEST(Activity, Base_WhenTwistAboveThreshold) {
  Cmd prev;
  Cmd c = prev;
  c.base.vx_mps = 0.003;
  c.base.vy_mps = 0.003;  // |v| = 0.00424 < 0.005
  EXPECT_EQ(flags(prev, c), 0U);
  c.base.vy_mps = 0.004;  // |v| = 0.005 exactly: not strictly above
  EXPECT_EQ(flags(prev, c), 0U);
  c.base.vy_mps = 0.0041;
  EXPECT_EQ(flags(prev, c), io::kActiveBase);
  Cmd yaw = prev;
  yaw.base.wz_radps = -0.02;
  EXPECT_EQ(flags(prev, yaw), io::kActiveBase);
  // A constant non-zero twist stays active: the operator is holding the pad.
  EXPECT_EQ(flags(yaw, yaw), io::kActiveBase);
}

TEST(Activity, AllComponents_Together) {
  Cmd prev;
  Cmd c;
  c.head_pan_tilt_rad = {0.01, 0.0};
  c.torso_lift_m = 0.05;
  c.arm_q_rad[0][2] = 0.01;
  c.arm_q_rad[1][2] = 0.01;
  c.base.vx_mps = 0.1;
  EXPECT_EQ(flags(prev, c, {true, true}, 0.0), io::kActiveHead | io::kActiveTorso |
                                                   io::kActiveLeftArm | io::kActiveRightArm |
                                                   io::kActiveBase);
}

TEST(Activity, FloatInstantiation_MatchesDouble) {
  io::Command<float> prev;
  io::Command<float> c;
  c.head_pan_tilt_rad[0] = 0.001F;  // 0.5 rad/s at 500 Hz
  c.base.wz_radps = 0.005F;         // below 0.01 rad/s
  const auto t = make_activity_thresholds(ActivityParams<float>{}, 0.002F);
  EXPECT_EQ(active_flags(prev, c, {false, false}, 0.0F, t), io::kActiveHead);
}

// --- ArmActivityMeter: the arms at a person's scale -----------------------------------

/// Ticks of an engaged right arm whose joint 3 follows `q_of_tick`, with the hand arriving
/// at 90 Hz (the command holds between rig samples, as the core's does); returns how many
/// ticks were active.
template <class F>
int active_ticks(int ticks, F q_of_tick) {
  ArmActivityMeter<double> meter(thresholds());
  Cmd prev;
  int active = 0;
  for (int k = 0; k < ticks; ++k) {
    Cmd cur = prev;
    const int frame = static_cast<int>(k * kPeriodS * 90.0);
    cur.arm_q_rad[1][2] = q_of_tick(static_cast<int>(frame / (90.0 * kPeriodS)));
    const std::uint32_t b = meter.step(prev, cur, {false, true}, 0.0);
    active += (b & io::kActiveRightArm) != 0 ? 1 : 0;
    prev = cur;
  }
  return active;
}

TEST(ArmActivity, StillHandTrembling_IsNotActive) {
  // GIVEN 2 s of a 10 Hz tremor of 0.3 mrad on a joint (0.3 mm at a 1 m lever), in 90 Hz
  // steps: tick by tick each step reads as 0.1 rad/s and more
  const int n =
      active_ticks(1000, [](int k) { return 3e-4 * std::sin(6.283 * 10.0 * k * kPeriodS); });
  // THEN the low-passed rate stays under the threshold: never active
  EXPECT_EQ(n, 0);
  Cmd a;
  Cmd b;
  b.arm_q_rad[1][2] = 3e-4 * std::sin(6.283 * 10.0 * 0.011);
  EXPECT_NE(flags(a, b, {false, true}) & io::kActiveRightArm, 0U);  // the tick-level answer
}

TEST(ArmActivity, DeliberateMotionInRigSteps_IsActiveThroughout) {
  // GIVEN a joint moving at 0.2 rad/s for 1 s, in 90 Hz steps (zero change on most ticks)
  const int n = active_ticks(500, [](int k) { return 0.2 * k * kPeriodS; });
  // THEN active from the second rig sample on (the filter's rise, 12 ticks) to the end
  EXPECT_EQ(n, 488);
}

TEST(ArmActivity, PausedArmNeverActive_GripperChangeAlwaysIs) {
  ArmActivityMeter<double> meter(thresholds());
  Cmd prev;
  Cmd cur = prev;
  cur.arm_q_rad[0][0] = 0.01;  // 5 rad/s for a tick: far above the threshold
  EXPECT_EQ(meter.step(prev, cur, {false, false}, 0.0) & io::kActiveLeftArm, 0U);
  Cmd grip = cur;
  grip.gripper_closed[0] = true;
  EXPECT_NE(meter.step(cur, grip, {true, false}, 0.0) & io::kActiveLeftArm, 0U);
}

TEST(ArmActivity, OtherComponentsAreActiveFlagsOwn) {
  ArmActivityMeter<double> meter(thresholds());
  Cmd prev;
  Cmd cur = prev;
  cur.head_pan_tilt_rad[0] = 0.01;
  cur.base.vx_mps = 0.1;
  EXPECT_EQ(meter.step(prev, cur, {false, false}, 0.0), io::kActiveHead | io::kActiveBase);
}

}  // namespace
}  // namespace teleop::control
