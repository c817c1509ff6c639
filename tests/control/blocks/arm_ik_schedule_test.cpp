// ArmIkSchedule (firmware/control/arm_ik_schedule.hpp) on its own, with a scripted solver
// (scripted_ik.hpp): which answers become the goal (invalid, out of reach and no closer, a
// jump beyond ik_jump are held) and the glide in equal steps within the speed and soft
// limits. Joint values are binary fractions, so every expected command is exact. The sliced
// search: arm_ik_schedule_sliced_test.cpp; the real TIAGo solver: *_tiago_test.cpp.

#include "firmware/control/arm_ik_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"
#include "tests/control/blocks/scripted_ik.hpp"

namespace teleop::control {
namespace {

using block_testing::answer;
using block_testing::d;
using block_testing::g_target_calls;
using block_testing::ik_script;
using block_testing::Joints;
using block_testing::kPointArm;
using block_testing::one;
using block_testing::schedule;
using block_testing::ScriptedIk;
using block_testing::Target;
using block_testing::target;
using kinematics::IkStatus;

TEST(ArmIkSchedule, ASolvedAnswerWithinOneStepIsTheCommandOnTheSameTick) {
  auto s = schedule();
  ik_script<double>().answer = answer(one(0, 0.0625));
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  EXPECT_EQ(q, one(0, 0.0625));
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_FALSE(out.reach);
  EXPECT_FALSE(out.velocity);
  EXPECT_EQ(ik_script<double>().last_seed, Joints<double>{});  // solved from the command
}

TEST(ArmIkSchedule, SolvesOnlyOnIkTicks_AndAsksForTheTargetOnlyThen) {
  auto s = schedule(2);
  ik_script<double>().answer = answer(one(0, 0.0625));
  const Target<double> t = target();
  Joints<double> q{};
  s.tick(false, t, q);
  EXPECT_EQ(ik_script<double>().solves, 0);
  EXPECT_EQ(g_target_calls, 0);
  EXPECT_EQ(q, Joints<double>{});
  s.tick(true, t, q);
  EXPECT_EQ(ik_script<double>().solves, 1);
  EXPECT_EQ(g_target_calls, 1);
}

TEST(ArmIkSchedule, GlideSplitsTheWayIntoEqualStepsUntilTheNextAnswerIsDue) {
  // GIVEN an IK tick every 4 ticks WHEN an answer 0.5 rad (j0) and -0.25 rad (j1) away lands
  auto s = schedule(4, 0, 0.5);
  Joints<double> goal = one(0, 0.5);
  goal[1] = -0.25;
  ik_script<double>().answer = answer(goal);
  Joints<double> q{};
  s.tick(true, target(), q);
  // THEN the command covers a quarter of the way on each of the 4 ticks, and stays there
  EXPECT_EQ(q[0], 0.125);
  EXPECT_EQ(q[1], -0.0625);
  s.tick(false, target(), q);
  EXPECT_EQ(q[0], 0.25);
  s.tick(false, target(), q);
  EXPECT_EQ(q[0], 0.375);
  s.tick(false, target(), q);
  EXPECT_EQ(q, goal);
  s.tick(false, target(), q);
  EXPECT_EQ(q, goal);
}

TEST(ArmIkSchedule, NoJointMovesMoreThanMaxStep_AStepOfExactlyMaxStepIsNotFlagged) {
  // answer 0.5 rad away every tick, 0.125 rad per tick: 0.125, 0.25, 0.375 (limited), 0.5
  auto s = schedule();
  ik_script<double>().answer = answer(one(3, 0.5));
  Joints<double> q{};
  for (int k = 1; k <= 3; ++k) {
    const ScheduleOut out = s.tick(true, target(), q);
    EXPECT_EQ(q, one(3, 0.125 * k)) << "tick " << k;
    EXPECT_TRUE(out.velocity) << "tick " << k;
  }
  const ScheduleOut last = s.tick(true, target(), q);
  EXPECT_EQ(q, one(3, 0.5));
  EXPECT_FALSE(last.velocity);
}

TEST(ArmIkSchedule, EachJointKeepsItsOwnMaxStep) {
  Joints<double> steps{};
  steps.fill(0.125);
  steps[5] = 0.03125;
  ik_script<double>() = {};
  ArmIkSchedule<double, ScriptedIk<double>> s(kPointArm, steps, 0.5, 1, 0);
  Joints<double> goal{};
  goal.fill(0.25);
  ik_script<double>().answer = answer(goal);
  Joints<double> q{};
  s.tick(true, target(), q);
  EXPECT_EQ(q[0], 0.125);
  EXPECT_EQ(q[5], 0.03125);  // not a scaled line: each joint is clamped on its own
}

TEST(ArmIkSchedule, AnAnswerJumpingExactlyIkJumpIsAccepted_JustPastItIsHeld) {
  auto at = schedule();
  ik_script<double>().answer = answer(one(6, -0.5));
  Joints<double> q{};
  const ScheduleOut ok = at.tick(true, target(), q);
  EXPECT_EQ(q, one(6, -0.125));
  EXPECT_FALSE(ok.reach);

  auto past = schedule();
  ik_script<double>().answer = answer(one(6, -0.5 - 1.0 / (1 << 20)));
  Joints<double> p{};
  const ScheduleOut held = past.tick(true, target(), p);
  EXPECT_EQ(p, Joints<double>{});
  EXPECT_EQ(held.ik_status, IkStatus::kSolved);  // the answer's own status ...
  EXPECT_TRUE(held.reach);                       // ... flagged as a reach problem
}

TEST(ArmIkSchedule, ANonFiniteAnswerIsHeld) {
  auto s = schedule();
  ik_script<double>().answer = answer(one(2, std::numeric_limits<double>::quiet_NaN()));
  Joints<double> q{};
  EXPECT_TRUE(s.tick(true, target(), q).reach);
  EXPECT_EQ(q, Joints<double>{});
}

TEST(ArmIkSchedule, InvalidInputHolds_EvenInTheMiddleOfAGlide) {
  // GIVEN a glide toward 0.5 rad (IK every 4 ticks) half done
  auto s = schedule(4, 0, 0.5);
  ik_script<double>().answer = answer(one(0, 0.5));
  Joints<double> q{};
  s.tick(true, target(), q);
  s.tick(false, target(), q);
  ASSERT_EQ(q, one(0, 0.25));
  // WHEN the next solve says the input is invalid (its q: whatever, here the goal)
  ik_script<double>().answer = answer(one(0, 0.5), IkStatus::kInvalidInput);
  const ScheduleOut out = s.tick(true, target(), q);
  // THEN the command stops where it is, for the rest of the period too
  EXPECT_EQ(q, one(0, 0.25));
  EXPECT_EQ(out.ik_status, IkStatus::kInvalidInput);
  EXPECT_TRUE(out.reach);
  for (int k = 0; k < 3; ++k) {
    const ScheduleOut between = s.tick(false, target(), q);
    EXPECT_EQ(q, one(0, 0.25));
    EXPECT_EQ(between.ik_status, IkStatus::kInvalidInput);  // the last solve's status
  }
}

TEST(ArmIkSchedule, AnOutOfReachAnswerCloserThanTheCommandIsFollowed) {
  // the command is 0.25 m from the target; the nearest pose 0.125 m
  auto s = schedule();
  ik_script<double>().answer = answer(one(0, 0.0625), IkStatus::kOutOfReach, 0.125, 0.0);
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  EXPECT_EQ(q, one(0, 0.0625));
  EXPECT_EQ(out.ik_status, IkStatus::kOutOfReach);
  EXPECT_TRUE(out.reach);
}

TEST(ArmIkSchedule, AnOutOfReachAnswerExactlyAsFarAsTheCommandIsHeld_AsIsAFartherOne) {
  for (const double err : {0.25, 0.5}) {
    auto s = schedule();
    ik_script<double>().answer = answer(one(0, 0.0625), IkStatus::kOutOfReach, err, 0.0);
    Joints<double> q{};
    const ScheduleOut out = s.tick(true, target(), q);
    EXPECT_EQ(q, Joints<double>{}) << "error " << err;
    EXPECT_EQ(out.ik_status, IkStatus::kOutOfReach);
    EXPECT_TRUE(out.reach);
  }
}

TEST(ArmIkSchedule, OrientationErrorWeighsATenthOfAMetrePerRadian) {
  // 0.125 m + 0.1 * 1.0 rad = 0.225 < 0.25: followed; 0.125 + 0.1 * 1.5 = 0.275: held
  auto closer = schedule();
  ik_script<double>().answer =
      answer(one(0, 0.0625), IkStatus::kOrientationUnreachable, 0.125, 1.0);
  Joints<double> q{};
  closer.tick(true, target(), q);
  EXPECT_EQ(q, one(0, 0.0625));

  auto farther = schedule();
  ik_script<double>().answer =
      answer(one(0, 0.0625), IkStatus::kOrientationUnreachable, 0.125, 1.5);
  Joints<double> p{};
  EXPECT_TRUE(farther.tick(true, target(), p).reach);
  EXPECT_EQ(p, Joints<double>{});
}

TEST(ArmIkSchedule, TheCommandNeverLeavesTheSoftLimits_EvenIfAnAnswerDoes) {
  // TIAGo's arm_1: soft limits [-67.5 deg + 0.07, 90 deg - 0.07]
  const auto& spec = robots::kTiagoSpec.arms[robots::kLeft];
  auto s = schedule<double>(1, 0, 0.125, spec);
  const double hi = spec.joints[0].soft_upper_rad();
  Joints<double> q = one(0, hi - 0.0625);
  ik_script<double>().answer = answer(one(0, hi + 0.0625));
  s.tick(true, target(), q);
  EXPECT_EQ(q[0], hi);
  const double lo = spec.joints[0].soft_lower_rad();
  q = one(0, lo + 0.0625);
  ik_script<double>().answer = answer(one(0, lo - 0.0625));
  s.tick(true, target(), q);
  EXPECT_EQ(q[0], lo);
}

TEST(ArmIkSchedule, StopDropsTheGlideAndForgetsTheLastStatus) {
  auto s = schedule(4, 0, 0.5);
  ik_script<double>().answer = answer(one(0, 0.5), IkStatus::kOutOfReach, 0.125);
  Joints<double> q{};
  ASSERT_TRUE(s.tick(true, target(), q).reach);
  s.stop();
  const ScheduleOut out = s.tick(false, target(), q);
  EXPECT_EQ(q, one(0, 0.125));  // the rest of the glide is not carried out
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_FALSE(out.reach);
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class ArmIkScheduleTyped : public ::testing::Test {};
TYPED_TEST_SUITE(ArmIkScheduleTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(ArmIkScheduleTyped, GlideJumpAndReachRulesAreExact_InEveryScalar) {
  using S = TypeParam;
  auto s = schedule<S>(4, 0, 0.5);
  ik_script<S>().answer = answer<S>(one<S>(0, 0.5));
  Joints<S> q{};
  for (int k = 1; k <= 4; ++k) {
    s.tick(k == 1, target<S>(), q);
    ASSERT_EQ(d(q[0]), 0.125 * k) << "tick " << k;
  }
  ik_script<S>().answer = answer<S>(one<S>(0, 1.0 + 1.0 / 1024.0));  // past the limit, and
  s.tick(true, target<S>(), q);                                      // a jump of 0.5 + 2^-10
  EXPECT_EQ(d(q[0]), 0.5);
  auto far = schedule<S>();
  ik_script<S>().answer = answer<S>(one<S>(0, 0.0625), IkStatus::kOutOfReach, 0.25);
  Joints<S> p{};
  EXPECT_TRUE(far.tick(true, target<S>(), p).reach);
  EXPECT_EQ(d(p[0]), 0.0);  // exactly as far as the command: held
}

}  // namespace
}  // namespace teleop::control
