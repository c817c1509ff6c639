// ArmIkSchedule (firmware/control/arm_ik_schedule.hpp) with a scripted sliced solver
// (scripted_ik.hpp): the work budget handed to the search, kPending while a search has no
// answer, the arm closing only on its last accepted answer meanwhile, conclude() with an
// answer in hand, and stop() dropping a pending search. Then the schedule's envelope over
// random scripted answers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "firmware/control/arm_ik_schedule.hpp"
#include "tests/control/blocks/scripted_ik.hpp"

namespace teleop::control {
namespace {

using block_testing::answer;
using block_testing::g_target_calls;
using block_testing::ik_script;
using block_testing::Joints;
using block_testing::one;
using block_testing::schedule;
using block_testing::ScriptedIk;
using block_testing::SlicedScriptedIk;
using block_testing::Target;
using block_testing::target;
using kinematics::IkStatus;

using Sliced = ArmIkSchedule<double, SlicedScriptedIk<double>>;

TEST(ArmIkSchedule, TheWorkBudgetIsHandedToTheSearch_AndAQuickSearchAnswersOnItsTick) {
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().answer = answer(one(0, 0.0625));
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  EXPECT_EQ(ik_script<double>().last_budget, 4);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_EQ(q, one(0, 0.0625));
}

TEST(ArmIkSchedule, ASearchOverBudgetIsPendingAndContinuesOnTheTargetItStartedWith) {
  // GIVEN a search that needs 3 IK ticks and no earlier answer
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().steps = 3;
  ik_script<double>().answer = answer(one(0, 0.0625));
  const Target<double> t = target();
  Joints<double> q{};
  // THEN two pending ticks that hold the command (no goal yet) and ask for no new target
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(s.tick(true, t, q).ik_status, IkStatus::kPending) << "tick " << k;
    EXPECT_EQ(q, Joints<double>{}) << "tick " << k;
  }
  EXPECT_EQ(g_target_calls, 1);
  EXPECT_EQ(ik_script<double>().solves, 1);
  // AND the third tick answers
  EXPECT_EQ(s.tick(true, t, q).ik_status, IkStatus::kSolved);
  EXPECT_EQ(q, one(0, 0.0625));
  EXPECT_EQ(ik_script<double>().resumes, 3);
}

TEST(ArmIkSchedule, APendingArmClosesOnItsLastAcceptedAnswer_NeverBeyondIt) {
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().answer = answer(one(0, 0.25));
  Joints<double> q{};
  s.tick(true, target(), q);
  ASSERT_EQ(q, one(0, 0.125));  // half way, speed limited
  // WHEN the next search takes 4 ticks
  ik_script<double>().steps = 4;
  ik_script<double>().answer = answer(one(0, 0.375));
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kPending);
  EXPECT_EQ(q, one(0, 0.25));  // arrives at the last answer ...
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kPending);
  EXPECT_EQ(q, one(0, 0.25));  // ... and stays there
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kPending);
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kSolved);
  EXPECT_EQ(q, one(0, 0.375));
}

TEST(ArmIkSchedule, APendingArmAfterARejectedAnswerHolds) {
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().answer = answer(one(0, 0.25));
  Joints<double> q{};
  s.tick(true, target(), q);
  ik_script<double>().answer = answer(one(0, 1.0));  // a jump: held, and no goal any more
  s.tick(true, target(), q);
  ASSERT_EQ(q, one(0, 0.125));
  ik_script<double>().steps = 3;
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kPending);
  EXPECT_EQ(q, one(0, 0.125));
}

TEST(ArmIkSchedule, ASearchOutOfBudgetWithAnAnswerInHandConcludesWithIt) {
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().steps = 10;
  ik_script<double>().answer_after = 1;
  ik_script<double>().answer = answer(one(0, 0.0625));
  ik_script<double>().concluded = answer(one(1, 0.03125));
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  EXPECT_EQ(ik_script<double>().concludes, 1);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_EQ(q, one(1, 0.03125));  // the concluded answer, checked and taken like any other
}

TEST(ArmIkSchedule, StopDropsAPendingSearch_SoTheNextIkTickStartsAFreshOne) {
  Sliced s = schedule<double, SlicedScriptedIk<double>>(1, 4);
  ik_script<double>().steps = 5;
  const Target<double> t = target();
  Joints<double> q{};
  ASSERT_EQ(s.tick(true, t, q).ik_status, IkStatus::kPending);
  s.stop();
  EXPECT_EQ(s.tick(false, t, q).ik_status, IkStatus::kSolved);  // no longer pending
  s.tick(true, t, q);
  EXPECT_EQ(ik_script<double>().solves, 2);
  EXPECT_EQ(g_target_calls, 2);
}

// ---- the envelope over random answers ------------------------------------------------

/// Random scripted answers (any status, joints up to 0.6 rad away, beyond the soft limits
/// or NaN), random search lengths, IK ticks and stops: every tick every joint moves at most
/// max_step, and the command stays finite and inside the soft limits.
template <class Ik>
void fuzz_envelope(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::uniform_int_distribution<int> pick(0, 15);
  const IkStatus statuses[] = {IkStatus::kSolved, IkStatus::kOutOfReach,
                               IkStatus::kOrientationUnreachable, IkStatus::kInvalidInput};
  auto s = schedule<double, Ik>(1 + pick(rng) % 4, 4);
  const auto random_answer = [&](const Joints<double>& q) {
    Joints<double> a{};
    for (std::size_t j = 0; j < a.size(); ++j) {
      a[j] = pick(rng) == 0 ? std::numeric_limits<double>::quiet_NaN() : q[j] + u(rng);
    }
    return answer(a, statuses[pick(rng) % 4], 0.5 * std::abs(u(rng)), std::abs(u(rng)));
  };
  Joints<double> q{};
  int moved = 0;
  int at_limit = 0;
  for (int k = 0; k < 20000; ++k) {
    ik_script<double>().answer = random_answer(q);
    ik_script<double>().concluded = random_answer(q);
    ik_script<double>().steps = 1 + pick(rng) % 3;
    ik_script<double>().answer_after = pick(rng) % 4 - 1;
    if (pick(rng) == 0) {
      s.stop();
    }
    const Joints<double> prev = q;
    s.tick(pick(rng) < 8, target(), q);
    for (std::size_t j = 0; j < q.size(); ++j) {
      ASSERT_TRUE(std::isfinite(q[j])) << "tick " << k;
      ASSERT_LE(std::abs(q[j] - prev[j]), 0.125 + 1e-15) << "tick " << k;
      ASSERT_GE(q[j], -1.0) << "tick " << k;
      ASSERT_LE(q[j], 1.0) << "tick " << k;
      at_limit += std::abs(q[j]) == 1.0 ? 1 : 0;
    }
    moved += q != prev ? 1 : 0;
  }
  // not vacuous: the command moved often and sat on the soft limits at times
  EXPECT_GT(moved, 1000);
  EXPECT_GT(at_limit, 100);
}

TEST(ArmIkSchedule, OverRandomAnswersNoJointLeavesTheSpeedOrSoftLimits) {
  fuzz_envelope<ScriptedIk<double>>(11);
}

TEST(ArmIkSchedule, OverRandomSlicedAnswersNoJointLeavesTheSpeedOrSoftLimits) {
  fuzz_envelope<SlicedScriptedIk<double>>(12);
}

}  // namespace
}  // namespace teleop::control
