// The arms' IK schedule (ControlParams::arm_ik_period_ticks, arm_ik_work_per_tick; the
// microcontroller profile): tick by tick, which arm solves when, how each command glides
// between answers, and what a solve cut by its work budget does to the command and the
// status.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;

/// TIAGo's parameters with the arms taking turns every `period` ticks and `work` units per
/// IK tick.
ControlParams scheduled(int period, int work) {
  ControlParams p = profiles::kTiagoParams;
  p.arm_ik_period_ticks = period;
  p.arm_ik_work_per_tick = work;
  return p;
}

const ControlParams kAlternating = scheduled(2, 0);
const ControlParams kStarved = scheduled(1, 2);

using Joints = std::array<double, 7>;

Joints delta(const Joints& a, const Joints& b) {
  Joints d{};
  for (std::size_t j = 0; j < 7; ++j) d[j] = a[j] - b[j];
  return d;
}

double max_abs(const Joints& a) {
  double m = 0.0;
  for (const double v : a) m = std::max(m, std::abs(v));
  return m;
}

/// Engages both arms (clutch clicks) and lets the loop settle on an even tick.
void engage_both(Loop<double>& loop) {
  loop.run(5);
  loop.click_grip(kL);
  loop.click_grip(kR);
  loop.run(10);
  if (loop.core.tick() % 2 != 0) {
    loop.tick();
  }
}

TEST(ArmSchedule, PeriodTwo_ArmsSolveOnAlternateTicks_AndGlideInTwoEqualSteps) {
  // GIVEN both arms engaged and still, the next tick even (the left arm's IK tick)
  Loop<double> mcu(kAlternating);
  Loop<double> every_tick;  // the same operator, both arms solved every tick
  engage_both(mcu);
  engage_both(every_tick);
  ASSERT_EQ(mcu.core.tick(), every_tick.core.tick());
  const auto q0 = mcu.last.command.arm_q_rad;
  ASSERT_EQ(q0, every_tick.last.command.arm_q_rad);
  // WHEN both hands move 0.5 mm at once and then stay (small enough for no speed limit)
  mcu.move_hand(kL, 0.0, 0.0005, 0.0);
  mcu.move_hand(kR, 0.0, 0.0005, 0.0);
  every_tick.move_hand(kL, 0.0, 0.0005, 0.0);
  every_tick.move_hand(kR, 0.0, 0.0005, 0.0);
  const auto goal = every_tick.tick().command.arm_q_rad;  // one solve per arm: the answers
  ASSERT_GT(max_abs(delta(goal[kL], q0[kL])), 5e-4);
  ASSERT_GT(max_abs(delta(goal[kR], q0[kR])), 5e-4);
  ASSERT_EQ(every_tick.tick().command.arm_q_rad, goal);  // they were not rate limited
  const auto q1 = mcu.tick().command.arm_q_rad;
  const auto q2 = mcu.tick().command.arm_q_rad;
  const auto q3 = mcu.tick().command.arm_q_rad;
  const auto q4 = mcu.tick().command.arm_q_rad;
  // THEN tick 1 (even): the left arm solves and goes half way; the right one holds
  EXPECT_EQ(q1[kR], q0[kR]);
  // tick 2 (odd): the left arm covers the other half and arrives; the right one solves
  for (std::size_t j = 0; j < 7; ++j) {
    EXPECT_NEAR(q1[kL][j] - q0[kL][j], q2[kL][j] - q1[kL][j], 1e-12) << j;
    EXPECT_NEAR(q2[kL][j], goal[kL][j], 1e-12) << j;
  }
  EXPECT_GT(max_abs(delta(q2[kR], q1[kR])), 2e-4);
  // tick 3: the left arm solves the same target from its answer (no motion); the right arm
  // arrives; tick 4: the right arm's solve gives no motion either
  for (std::size_t j = 0; j < 7; ++j) {
    EXPECT_NEAR(q3[kL][j], goal[kL][j], 1e-12) << j;
    EXPECT_NEAR(q2[kR][j] - q1[kR][j], q3[kR][j] - q2[kR][j], 1e-12) << j;
    EXPECT_NEAR(q3[kR][j], goal[kR][j], 1e-12) << j;
    EXPECT_NEAR(q4[kR][j], goal[kR][j], 1e-12) << j;
  }
  EXPECT_EQ(mcu.last.status.arms[kL].ik_status,
            static_cast<std::uint8_t>(kinematics::IkStatus::kSolved));
}

TEST(ArmSchedule, PeriodTwo_StepsStayWithinTheJointSpeedLimits) {
  // A hand sweep fast enough to saturate the speed limits: every tick's joint step stays
  // within max velocity * period, on the gliding ticks too.
  Loop<double> mcu(kAlternating);
  engage_both(mcu);
  Joints prev = mcu.last.command.arm_q_rad[kR];
  bool limited = false;
  for (int k = 0; k < 200; ++k) {
    mcu.move_hand(kR, 0.0, 0.004, -0.004);
    const auto out = mcu.tick();
    const Joints& q = out.command.arm_q_rad[kR];
    for (std::size_t j = 0; j < 7; ++j) {
      const double cap = robots::kTiagoSpec.arms[kR].joints[j].max_velocity_radps / 500.0;
      ASSERT_LE(std::abs(q[j] - prev[j]), cap * (1.0 + 1e-9)) << "tick " << k << " joint " << j;
    }
    limited = limited || (out.status.limits_hit & io::kLimitJointVelocity) != 0;
    prev = q;
  }
  EXPECT_TRUE(limited);
}

TEST(ArmSchedule, StarvedBudget_PendingArmClosesOnItsLastAnswer_AndCatchesUp) {
  // GIVEN two work units per tick: a solve with no exact answer after its warm step (the
  // hand ran ahead of the rate-limited command, so the full search must scan) continues
  // over several ticks, reported as kPending. Meanwhile the arm only closes on its last
  // accepted answer: each joint moves monotonically toward it, within its speed limit.
  Loop<double> loop(kStarved);
  engage_both(loop);
  int pending_ticks = 0;
  int moving_pending = 0;
  Joints prev = loop.last.command.arm_q_rad[kR];
  Joints prev_step{};
  bool prev_pending = false;
  for (int k = 0; k < 600; ++k) {
    if (k < 20) {
      loop.move_hand(kR, 0.0, 0.008, -0.004);  // 9 mm a tick: the command falls behind
    }
    const auto out = loop.tick();
    const Joints& q = out.command.arm_q_rad[kR];
    const Joints step = delta(q, prev);
    const bool pending =
        out.status.arms[kR].ik_status == static_cast<std::uint8_t>(kinematics::IkStatus::kPending);
    for (std::size_t j = 0; j < 7; ++j) {
      const double cap = robots::kTiagoSpec.arms[kR].joints[j].max_velocity_radps / 500.0;
      ASSERT_LE(std::abs(step[j]), cap * (1.0 + 1e-9)) << "tick " << k;
      if (pending && prev_pending) {
        // the same goal as the tick before: no joint turns back
        ASSERT_GE(step[j] * prev_step[j], 0.0) << "tick " << k << " joint " << j;
      }
    }
    pending_ticks += pending ? 1 : 0;
    moving_pending += pending && max_abs(step) > 0.0 ? 1 : 0;
    prev = q;
    prev_step = step;
    prev_pending = pending;
  }
  EXPECT_GT(pending_ticks, 10);
  EXPECT_GT(moving_pending, 0);
  // The hand came to rest: the arm caught up and the answer is exact again.
  EXPECT_EQ(loop.last.status.arms[kR].ik_status,
            static_cast<std::uint8_t>(kinematics::IkStatus::kSolved));
  EXPECT_EQ(max_abs(delta(loop.tick().command.arm_q_rad[kR], prev)), 0.0);
  std::printf("[ starved budget ] %d pending ticks, %d of them moving\n", pending_ticks,
              moving_pending);
}

TEST(ArmSchedule, PausingDropsAPendingSolve) {
  // A solve pending when the clutch pauses the arm is dropped: the paused arm is still and
  // reports no IK status of its own; re-engaging starts from the current command. Without
  // catch-up waypoints (their warm answers seldom leave a search pending), the hand itself
  // is solved.
  ControlParams p = kStarved;
  p.arm_catch_up_mps = 0.0;
  Loop<double> loop(p);
  engage_both(loop);
  bool saw_pending = false;
  for (int k = 0; k < 20 && !saw_pending; ++k) {
    loop.move_hand(kR, 0.0, 0.008, -0.004);
    saw_pending = loop.tick().status.arms[kR].ik_status ==
                  static_cast<std::uint8_t>(kinematics::IkStatus::kPending);
  }
  ASSERT_TRUE(saw_pending);
  loop.click_grip(kR);  // pause
  const auto held = loop.last.command.arm_q_rad[kR];
  const auto out = loop.run(20);
  EXPECT_FALSE(out.status.arms[kR].engaged);
  EXPECT_EQ(out.command.arm_q_rad[kR], held);
  EXPECT_EQ(out.status.arms[kR].ik_status,
            static_cast<std::uint8_t>(kinematics::IkStatus::kSolved));
  loop.grip(kR, true);  // engage again: that tick does not move the arm
  EXPECT_EQ(loop.tick().command.arm_q_rad[kR], held);
}

}  // namespace
}  // namespace teleop::control
