// ArmIkSchedule (firmware/control/arm_ik_schedule.hpp) with the real TIAGo solver
// (kinematics::TiagoArmIk on robots::kTiagoSpec.arms[0]) and a fixed hand target: the
// schedule's safety envelope (speed and soft limits every tick, branch jumps, unreachable
// and invalid targets) and the bounded search, without a Core.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "firmware/control/arm_ik_schedule.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;
using kinematics::IkStatus;

constexpr double kDt = 0.002;
const kinematics::ArmSpec& kArm = robots::kTiagoSpec.arms[robots::kLeft];

template <class S>
using Joints = std::array<S, kinematics::kArmJoints>;
template <class S>
using TiagoSchedule = ArmIkSchedule<S, kinematics::TiagoArmIk<S>>;

/// The speed limit per tick (velocity scale 1) and TIAGo's parameters' IK jump (pi/3).
template <class S>
Joints<S> max_steps() {
  Joints<S> s{};
  for (std::size_t j = 0; j < s.size(); ++j) {
    s[j] = c<S>(kArm.joints[j].max_velocity_radps * kDt);
  }
  return s;
}

template <class S>
TiagoSchedule<S> tiago_schedule(int work = 0) {
  return TiagoSchedule<S>(kArm, max_steps<S>(), c<S>(profiles::kTiagoParams.arm_max_ik_jump_rad), 1,
                          work);
}

template <class S>
Joints<S> home() {
  Joints<S> q{};
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = c<S>(robots::kTiagoSpec.home_q_rad[robots::kLeft][j]);
  }
  return q;
}

/// Runs `n` IK ticks toward `target`, checking the envelope on every tick; returns the last
/// status.
template <class S>
ScheduleOut follow(TiagoSchedule<S>& s, const math::Pose<S>& target, Joints<S>& q, int n,
                   double slack = 0.0) {
  const Joints<S> steps = max_steps<S>();
  ScheduleOut out;
  for (int k = 0; k < n; ++k) {
    const Joints<S> prev = q;
    out = s.tick(
        true, [&] { return target; }, q);
    for (std::size_t j = 0; j < q.size(); ++j) {
      EXPECT_LE(d(math::abs(q[j] - prev[j])), d(steps[j]) + slack) << "tick " << k << " j" << j;
      EXPECT_GE(d(q[j]), d(s.ik().chain().lower(j))) << "tick " << k << " j" << j;
      EXPECT_LE(d(q[j]), d(s.ik().chain().upper(j))) << "tick " << k << " j" << j;
    }
  }
  return out;
}

template <class S>
double distance(const TiagoSchedule<S>& s, const Joints<S>& q, const math::Pose<S>& target) {
  return d(math::norm(math::Vec3<S>(s.ik().chain().fk(q).translation - target.translation)));
}

TEST(ArmIkSchedule, TiagoTargetAtTheCurrentPoseIsSolvedWhereTheArmIs) {
  TiagoSchedule<double> s = tiago_schedule<double>();
  Joints<double> q = home<double>();
  const math::Pose<double> here = s.ik().chain().fk(q);
  const ScheduleOut out = s.tick(
      true, [&] { return here; }, q);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_FALSE(out.reach);
  EXPECT_FALSE(out.velocity);
  for (std::size_t j = 0; j < q.size(); ++j) {
    EXPECT_NEAR(q[j], home<double>()[j], 1e-12) << "j" << j;
  }
}

TEST(ArmIkSchedule, TiagoFiveCentimetreMoveIsFollowedWithinTheLimits_AndReachesTheTarget) {
  TiagoSchedule<double> s = tiago_schedule<double>();
  Joints<double> q = home<double>();
  math::Pose<double> target = s.ik().chain().fk(q);
  target.translation.x() += 0.05;
  const ScheduleOut out = follow(s, target, q, 300, 1e-15);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_FALSE(out.reach);
  EXPECT_FALSE(out.velocity);  // arrived: the last steps are below the limit
  EXPECT_LT(distance(s, q, target), 1e-9);
}

TEST(ArmIkSchedule, TiagoBranchJumpBeyondIkJumpIsHeld) {
  // GIVEN a target whose answer from home is on another branch: arm_1 at its upper limit
  TiagoSchedule<double> s = tiago_schedule<double>();
  Joints<double> q = home<double>();
  Joints<double> there = q;
  there[0] = s.ik().chain().upper(0);
  there[3] = 0.5;
  const math::Pose<double> target = s.ik().chain().fk(there);
  const kinematics::IkResult<double, 7> r = s.ik().solve(target, q);
  double jump = 0.0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    jump = std::max(jump, std::abs(r.q[j] - q[j]));
  }
  ASSERT_EQ(r.status, IkStatus::kSolved);
  ASSERT_GT(jump, profiles::kTiagoParams.arm_max_ik_jump_rad);
  // WHEN the schedule solves it THEN the arm holds and flags the reach
  const ScheduleOut out = s.tick(
      true, [&] { return target; }, q);
  EXPECT_EQ(q, home<double>());
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_TRUE(out.reach);
}

TEST(ArmIkSchedule, TiagoTargetFarOutOfReachLeavesTheArmStill_NotChattering) {
  TiagoSchedule<double> s = tiago_schedule<double>();
  Joints<double> q = home<double>();
  math::Pose<double> target = s.ik().chain().fk(q);
  target.translation.x() += 2.0;
  for (int k = 0; k < 200; ++k) {
    const ScheduleOut out = s.tick(
        true, [&] { return target; }, q);
    ASSERT_EQ(out.ik_status, IkStatus::kOutOfReach) << "tick " << k;
    ASSERT_TRUE(out.reach) << "tick " << k;
    ASSERT_EQ(q, home<double>()) << "tick " << k;
  }
}

TEST(ArmIkSchedule, TiagoNonFiniteTargetIsInvalidInput_AndHolds) {
  TiagoSchedule<double> s = tiago_schedule<double>();
  Joints<double> q = home<double>();
  math::Pose<double> target = s.ik().chain().fk(q);
  target.translation.y() = std::numeric_limits<double>::quiet_NaN();
  const ScheduleOut out = s.tick(
      true, [&] { return target; }, q);
  EXPECT_EQ(out.ik_status, IkStatus::kInvalidInput);
  EXPECT_TRUE(out.reach);
  EXPECT_EQ(q, home<double>());
}

TEST(ArmIkSchedule, TiagoBoundedSearchIsPendingWithTheArmStill_ThenAnswersAndArrives) {
  // GIVEN one work unit per IK tick and a target the warm branch cannot reach (arm_1 0.45 rad
  // below its upper limit, the elbow 0.95 rad): the search needs a scan
  TiagoSchedule<double> s = tiago_schedule<double>(1);
  Joints<double> q = home<double>();
  Joints<double> there = q;
  there[0] = s.ik().chain().upper(0) - 0.45;
  there[3] = 0.95;
  const math::Pose<double> target = s.ik().chain().fk(there);
  int targets = 0;
  const auto make_target = [&] {
    ++targets;
    return target;
  };
  ASSERT_EQ(s.tick(true, make_target, q).ik_status, IkStatus::kPending);
  // THEN the arm stays still while pending (no earlier answer), the target is made once
  int pending = 1;
  ScheduleOut out;
  while ((out = s.tick(true, make_target, q)).ik_status == IkStatus::kPending && pending < 1000) {
    ++pending;
    ASSERT_EQ(q, home<double>()) << "pending tick " << pending;
  }
  EXPECT_EQ(targets, 1);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  EXPECT_LT(pending, 1000);
  // AND the answer is followed to the target within the limits
  follow(s, target, q, 1000, 1e-15);
  EXPECT_LT(distance(s, q, target), 1e-6);
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class ArmIkScheduleTiagoTyped : public ::testing::Test {};
TYPED_TEST_SUITE(ArmIkScheduleTiagoTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(ArmIkScheduleTiagoTyped, CentimetreMoveStaysInsideTheEnvelopeAndArrives) {
  using S = TypeParam;
  TiagoSchedule<S> s = tiago_schedule<S>();
  Joints<S> q = home<S>();
  math::Pose<S> target = s.ik().chain().fk(q);
  target.translation.y() += c<S>(0.01);
  // (prev + step) - prev rounds in floating point; fixed-point sums are exact
  const double slack = std::is_same_v<S, float> ? 5e-7 : (std::is_same_v<S, double> ? 1e-15 : 0.0);
  const ScheduleOut out = follow(s, target, q, 200, slack);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
  const double tol = std::is_same_v<S, block_testing::Q16> ? 5e-4 : 1e-5;
  EXPECT_LT(distance(s, q, target), tol);
}

}  // namespace
}  // namespace teleop::control
