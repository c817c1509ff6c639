// ArmIkSchedule's catch-up (firmware/control/arm_ik_schedule.hpp) with a scripted solver on
// the point arm (scripted_ik.hpp: the tool at the origin whatever the joints, so the hand
// target 0.25 m away stays 0.25 m from every command): a hand more than one catch-up step
// away is solved at a waypoint one step toward it; the glide toward the answer keeps its
// direction within the speed limits; the branch-jump test and the reach rule still hold
// (after a waypoint answer not taken, the hand itself is solved once). Values are binary
// fractions: exact.

#include <gtest/gtest.h>

#include "firmware/control/arm_ik_schedule.hpp"
#include "tests/control/blocks/block_support.hpp"
#include "tests/control/blocks/scripted_ik.hpp"

namespace teleop::control {
namespace {

using block_testing::answer;
using block_testing::ik_script;
using block_testing::Joints;
using block_testing::kPointArm;
using block_testing::one;
using block_testing::schedule;
using block_testing::ScriptedIk;
using block_testing::SlicedScriptedIk;
using block_testing::target;
using kinematics::IkStatus;

constexpr double kStep = 0.0625;  // [m] catch-up step per IK tick

TEST(ArmIkScheduleCatchUp, AHandMoreThanAStepAwayIsSolvedAtAWaypointOneStepTowardIt) {
  auto s = schedule(1, 0, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(0, 0.0625));
  Joints<double> q{};
  s.tick(true, target(), q);
  EXPECT_TRUE(s.catching_up());
  const math::Pose<double>& w = ik_script<double>().last_target;
  EXPECT_EQ(w.translation, math::Vec3<double>(kStep, 0.0, 0.0));
  EXPECT_EQ(w.rotation, math::Mat3<double>::Identity());
  EXPECT_EQ(ik_script<double>().last_seed, Joints<double>{});  // seeded by the command
  EXPECT_EQ(q, one(0, 0.0625));
}

TEST(ArmIkScheduleCatchUp, AHandWithinOneStepIsSolvedItself) {
  auto s = schedule(1, 0, 0.125, kPointArm, 0.25);
  ik_script<double>().answer = answer(one(0, 0.0625));
  Joints<double> q{};
  s.tick(true, target(), q);
  EXPECT_FALSE(s.catching_up());
  EXPECT_EQ(ik_script<double>().last_target.translation, math::Vec3<double>(0.25, 0.0, 0.0));
}

TEST(ArmIkScheduleCatchUp, OffSolvesTheHandWhateverItsDistance) {
  auto s = schedule();
  ik_script<double>().answer = answer(one(0, 0.0625));
  Joints<double> q{};
  s.tick(true, target(), q);
  EXPECT_FALSE(s.catching_up());
  EXPECT_EQ(ik_script<double>().last_target.translation, math::Vec3<double>(0.25, 0.0, 0.0));
}

TEST(ArmIkScheduleCatchUp, AnAnswerTooFarForOneTickIsShortenedAsAWhole_ItsDirectionKept) {
  // GIVEN joint 0 to move 0.5 rad and joint 5 0.125 rad, 0.125 rad a tick each
  auto s = schedule(1, 0, 0.125, kPointArm, kStep);
  Joints<double> a{};
  a[0] = 0.5;
  a[5] = 0.125;
  ik_script<double>().answer = answer(a);
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  // THEN the whole way is scaled by 1/4 (without catch-up joint 5 would go all the way)
  EXPECT_EQ(q[0], 0.125);
  EXPECT_EQ(q[5], 0.03125);
  EXPECT_TRUE(out.velocity);
  EXPECT_FALSE(out.reach);
  EXPECT_EQ(out.ik_status, IkStatus::kSolved);
}

TEST(ArmIkScheduleCatchUp, PeriodTwo_TheShortenedWayFitsTwoTicks_InTwoEqualSteps) {
  auto s = schedule(2, 0, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(0, 0.5));
  Joints<double> q{};
  s.tick(true, target(), q);
  EXPECT_EQ(q, one(0, 0.125));
  s.tick(false, target(), q);
  EXPECT_EQ(q, one(0, 0.25));
}

TEST(ArmIkScheduleCatchUp, AWaypointAnswerOnAnotherBranchIsStillHeld) {
  auto s = schedule(1, 0, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(3, 0.5 + 1.0 / (1 << 20)));
  Joints<double> q{};
  const ScheduleOut out = s.tick(true, target(), q);
  EXPECT_TRUE(s.catching_up());
  EXPECT_EQ(q, Joints<double>{});
  EXPECT_TRUE(out.reach);
}

TEST(ArmIkScheduleCatchUp, AWaypointsNearestPoseIsFollowedOnlyWhenCloserThanTheCommand) {
  // The command is one step from its waypoint: a nearest pose 1/16 step nearer is taken,
  // one exactly a step away is not (and the hand itself is solved next).
  auto near = schedule(1, 0, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(0, 0.0625), IkStatus::kOutOfReach, kStep - kStep / 16.0);
  Joints<double> q{};
  const ScheduleOut taken = near.tick(true, target(), q);
  EXPECT_EQ(q, one(0, 0.0625));
  EXPECT_TRUE(taken.reach);

  auto far = schedule(1, 0, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(0, 0.0625), IkStatus::kOutOfReach, kStep);
  Joints<double> p{};
  const ScheduleOut held = far.tick(true, target(), p);
  EXPECT_EQ(p, Joints<double>{});
  EXPECT_TRUE(held.reach);
  EXPECT_EQ(held.ik_status, IkStatus::kOutOfReach);
  far.tick(true, target(), p);
  EXPECT_FALSE(far.catching_up());  // the hand itself, once
  EXPECT_EQ(ik_script<double>().last_target.translation, math::Vec3<double>(0.25, 0.0, 0.0));
  far.tick(true, target(), p);
  EXPECT_TRUE(far.catching_up());  // then waypoints again
}

TEST(ArmIkScheduleCatchUp, APendingSearchContinuesOnItsWaypoint_AndStopForgetsIt) {
  auto s = schedule<double, SlicedScriptedIk<double>>(1, 3, 0.125, kPointArm, kStep);
  ik_script<double>().answer = answer(one(0, 0.0625));
  ik_script<double>().steps = 2;
  Joints<double> q{};
  EXPECT_EQ(s.tick(true, target(), q).ik_status, IkStatus::kPending);
  EXPECT_TRUE(s.catching_up());
  EXPECT_EQ(ik_script<double>().solves, 1);
  s.tick(true, target(), q);
  EXPECT_EQ(ik_script<double>().solves, 1);  // the same search, on the same waypoint
  EXPECT_EQ(q, one(0, 0.0625));
  s.stop();
  EXPECT_FALSE(s.catching_up());
}

}  // namespace
}  // namespace teleop::control
