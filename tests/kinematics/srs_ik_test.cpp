#include "firmware/kinematics/srs_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "firmware/robots/srs_reference.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using testing::cast_joints;
using testing::cast_pose;
using testing::max_abs_diff;
using testing::mid_range;
using testing::pose_error_double;
using testing::random_joints;
using testing::scaled;

struct RoundTrip {
  int samples = 0;
  int solved = 0;
  int out_of_limits = 0;
  double max_position_error_m = 0.0;
  double max_orientation_error_rad = 0.0;
};

// FK targets from random in-limit joints, solved from `seed` (mid-range when cold, the
// configuration itself plus noise when warm).
template <class S>
RoundTrip round_trip(std::size_t side, int n, bool warm, std::uint64_t seed_value) {
  const SrsArmIk<S> ik(robots::kSrsSpec.arms[side]);
  const ChainKinematics<double, 7> ref(robots::kSrsSpec.arms[side]);
  std::mt19937_64 rng(seed_value);
  std::normal_distribution<double> noise(0.0, 0.05);
  RoundTrip rt;
  for (int i = 0; i < n; ++i) {
    const std::array<double, 7> q = random_joints(ref, rng);
    std::array<double, 7> seed = testing::mid_range(ref);
    if (warm) {
      for (double& s : (seed = q)) {
        s += noise(rng);
      }
    }
    const math::Pose<S> target = cast_pose<S>(ref.fk(q));
    const IkResult<S, 7> r = ik.solve(target, cast_joints<S>(seed));
    ++rt.samples;
    if (!ik.chain().within_limits(r.q)) {
      ++rt.out_of_limits;
    }
    if (r.status != IkStatus::kSolved) {
      continue;
    }
    ++rt.solved;
    // Error of the answer evaluated in double on the exact chain.
    const testing::PoseError e = pose_error_double(ref.fk(cast_joints<double>(r.q)), ref.fk(q));
    rt.max_position_error_m = std::max(rt.max_position_error_m, e.position_m);
    rt.max_orientation_error_rad = std::max(rt.max_orientation_error_rad, e.orientation_rad);
  }
  return rt;
}

TEST(SrsIk, RoundTripSolvesEveryTarget_WhenColdInDouble) {
  for (std::size_t side : {robots::kLeft, robots::kRight}) {
    const RoundTrip rt = round_trip<double>(side, scaled(100000), false, 11 + side);
    EXPECT_EQ(rt.solved, rt.samples) << "side " << side;
    EXPECT_EQ(rt.out_of_limits, 0);
    EXPECT_LT(rt.max_position_error_m, 1e-9);
    EXPECT_LT(rt.max_orientation_error_rad, 1e-9);
  }
}

TEST(SrsIk, RoundTripSolvesEveryTarget_WhenWarmInDouble) {
  const RoundTrip rt = round_trip<double>(robots::kRight, scaled(100000), true, 21);
  EXPECT_EQ(rt.solved, rt.samples);
  EXPECT_EQ(rt.out_of_limits, 0);
  EXPECT_LT(rt.max_position_error_m, 1e-9);
  EXPECT_LT(rt.max_orientation_error_rad, 1e-9);
}

TEST(SrsIk, RoundTripMeetsFloatTolerance_WhenColdInFloat) {
  const RoundTrip rt = round_trip<float>(robots::kLeft, scaled(100000), false, 31);
  EXPECT_GE(rt.solved, rt.samples * 999 / 1000);
  EXPECT_EQ(rt.out_of_limits, 0);
  EXPECT_LT(rt.max_position_error_m, 1e-4);
  EXPECT_LT(rt.max_orientation_error_rad, 1e-4);
}

// Follows `path(t)`, t in [0, 1], in `steps` warm solves and returns the largest ratio of the
// joint step [rad] to the target step (position [m] + 0.2 m/rad x orientation [rad]).
template <class Path>
double follow(const SrsArmIk<double>& ik, std::array<double, 7> q, const Path& path, int steps,
              int& unsolved) {
  double worst = 0.0;
  math::Pose<double> prev = path(0.0);
  unsolved = 0;
  for (int k = 1; k <= steps; ++k) {
    const math::Pose<double> target = path(static_cast<double>(k) / steps);
    const IkResult<double, 7> r = ik.solve(target, q);
    if (r.status != IkStatus::kSolved) {
      ++unsolved;
    }
    EXPECT_TRUE(ik.chain().within_limits(r.q));
    const testing::PoseError d = pose_error_double(prev, target);
    const double step = d.position_m + 0.2 * d.orientation_rad;
    worst = std::max(worst, max_abs_diff(r.q, q) / step);
    q = r.q;
    prev = target;
  }
  return worst;
}

TEST(SrsIk, JointStepsStayProportional_AlongAStraightLine) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kRight];
  const math::Pose<double> start = ik.chain().fk(home);
  const auto line = [&](double t) {
    math::Pose<double> p = start;
    p.translation += math::Vec3<double>(0.25, -0.15, 0.30) * t;
    return p;
  };
  int unsolved = 0;
  const double ratio = follow(ik, home, line, 2000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 20.0);  // rad per m: no branch flip (a flip is >= 1 rad in one step)
}

TEST(SrsIk, JointStepsStayProportional_AlongACircleWithTurningWrist) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kLeft];
  const math::Pose<double> start = ik.chain().fk(home);
  const auto circle = [&](double t) {
    const double a = 2.0 * M_PI * t;
    math::Pose<double> p = start;
    p.translation += math::Vec3<double>(0.0, 0.15 * (std::cos(a) - 1.0), 0.15 * std::sin(a));
    p.rotation = start.rotation * math::rot_z(0.6 * std::sin(a));
    return p;
  };
  int unsolved = 0;
  const double ratio = follow(ik, home, circle, 3000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 20.0);
}

TEST(SrsIk, StaysContinuous_ThroughTheStraightWrist) {
  // q6 goes from 0.3 to -0.3 rad and, at the path's midpoint, exactly through the wrist
  // singularity (axes 5 and 7 aligned), where q5 and q7 trade places but must not jump.
  // Every target must take the same branch there, whatever its rounding (FMA or not).
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kRight]);
  std::array<double, 7> qa = {0.3, 0.8, -0.2, 1.2, 0.41, 0.3, 0.1};
  std::array<double, 7> qb = qa;
  qb[5] = -0.3;
  const auto path = [&](double t) {
    std::array<double, 7> q{};
    for (std::size_t i = 0; i < 7; ++i) {
      q[i] = qa[i] + t * (qb[i] - qa[i]);
    }
    return ik.chain().fk(q);
  };
  int unsolved = 0;
  const double ratio = follow(ik, qa, path, 2000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 200.0);
}

TEST(SrsIk, StaysContinuous_ThroughANearlyStretchedElbow) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> qa = {0.2, 0.6, 0.3, 0.4, 0.2, -0.5, 0.3};
  std::array<double, 7> qb = qa;
  qb[3] = -0.4;  // elbow passes through straight (q4 = 0) on the way
  const auto path = [&](double t) {
    std::array<double, 7> q = qa;
    q[3] = qa[3] + t * (qb[3] - qa[3]) + 1e-3;
    return ik.chain().fk(q);
  };
  int unsolved = 0;
  const double ratio = follow(ik, qa, path, 2000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 200.0);
}

TEST(SrsIk, ReportsOutOfReach_WhenTargetIsBeyondTheArm) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kRight];
  math::Pose<double> target = ik.chain().fk(home);
  target.translation += math::Vec3<double>(2.0, 0.0, 0.0);
  const IkResult<double, 7> r = ik.solve(target, home);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
  // The nearest reachable pose with the orientation kept: the wrist centre stretched
  // (0.42 + 0.40 m) from the shoulder toward the target's wrist centre.
  const math::Vec3<double> shoulder(0.0, -0.15 - 0.36, 0.0);
  const math::Vec3<double> wrist_target =
      target.translation - target.rotation * math::Vec3<double>(0, 0, 0.226);
  EXPECT_LT(r.position_error_m, (wrist_target - shoulder).norm() - 0.82 + 1e-3);
}

TEST(SrsIk, ReportsOutOfReach_WhenTargetIsInsideTheShoulder) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kLeft];
  math::Pose<double> target = ik.chain().fk(home);
  // Wrist centre onto the shoulder point: the elbow cannot fold that far.
  target.translation =
      math::Vec3<double>(0.0, 0.15 + 0.36, 0.0) + target.rotation * math::Vec3<double>(0, 0, 0.226);
  const IkResult<double, 7> r = ik.solve(target, home);
  EXPECT_NE(r.status, IkStatus::kSolved);
  EXPECT_NE(r.status, IkStatus::kInvalidInput);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

TEST(SrsIk, KeepsPreviousJoints_WhenTargetHasNaN) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kLeft];
  math::Pose<double> target = ik.chain().fk(home);
  target.translation.x() = std::numeric_limits<double>::quiet_NaN();
  const IkResult<double, 7> r = ik.solve(target, home);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_EQ(r.q, home);
}

TEST(SrsIk, RejectsTarget_WhenRotationIsNotOrthonormal) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kLeft];
  math::Pose<double> target = ik.chain().fk(home);
  target.rotation *= 1.01;
  EXPECT_EQ(ik.solve(target, home).status, IkStatus::kInvalidInput);
  target = ik.chain().fk(home);
  target.rotation.col(2) = -target.rotation.col(2);  // a reflection, det = -1
  EXPECT_EQ(ik.solve(target, home).status, IkStatus::kInvalidInput);
}

TEST(SrsIk, ReturnsJointsInsideLimits_WhenSeedIsGarbage) {
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kRight];
  const math::Pose<double> target = ik.chain().fk(home);
  std::array<double, 7> garbage{};
  garbage.fill(std::numeric_limits<double>::infinity());
  garbage[2] = -100.0;
  const IkResult<double, 7> r = ik.solve(target, garbage);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

TEST(SrsIk, ReturnsThePreviousJoints_WhenTargetIsTheirOwnPose) {
  // Continuity at rest: a target equal to FK(q_prev) gives back q_prev (same branch, same psi).
  const SrsArmIk<double> ik(robots::kSrsSpec.arms[robots::kLeft]);
  std::mt19937_64 rng(5);
  for (int i = 0; i < scaled(2000); ++i) {
    const std::array<double, 7> q = random_joints(ik.chain(), rng);
    const IkResult<double, 7> r = ik.solve(ik.chain().fk(q), q);
    ASSERT_EQ(r.status, IkStatus::kSolved);
    EXPECT_LT(max_abs_diff(r.q, q), 1e-6);
  }
}

TEST(SrsIk, HomePoseHangsTheArmsWithForearmsForward) {
  for (std::size_t side : {robots::kLeft, robots::kRight}) {
    const ChainKinematics<double, 7> c(robots::kSrsSpec.arms[side]);
    std::array<math::Pose<double>, 8> f{};
    c.frames(robots::kSrsSpec.home_q_rad[side], f);
    const math::Vec3<double> shoulder = f[1].translation;
    const math::Vec3<double> elbow = f[3].translation;
    const math::Vec3<double> wrist = f[5].translation;
    EXPECT_LT((elbow - shoulder).normalized().z(), -0.99);  // upper arm down
    EXPECT_GT((wrist - elbow).normalized().x(), 0.99);      // forearm forward
  }
}

}  // namespace
}  // namespace teleop::kinematics
