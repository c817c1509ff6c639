#include "firmware/kinematics/g1_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "firmware/robots/g1.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using testing::cast_joints;
using testing::cast_pose;
using testing::max_abs_diff;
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

template <class S>
RoundTrip round_trip(std::size_t side, int n, bool warm, std::uint64_t seed_value) {
  const G1ArmIk<S> ik(robots::kG1Spec.arms[side]);
  const ChainKinematics<double, 7> ref(robots::kG1Spec.arms[side]);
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
    const IkResult<S, 7> r = ik.solve(cast_pose<S>(ref.fk(q)), cast_joints<S>(seed));
    ++rt.samples;
    if (!ik.chain().within_limits(r.q)) {
      ++rt.out_of_limits;
    }
    if (r.status != IkStatus::kSolved) {
      continue;
    }
    ++rt.solved;
    const testing::PoseError e = pose_error_double(ref.fk(cast_joints<double>(r.q)), ref.fk(q));
    rt.max_position_error_m = std::max(rt.max_position_error_m, e.position_m);
    rt.max_orientation_error_rad = std::max(rt.max_orientation_error_rad, e.orientation_rad);
  }
  return rt;
}

TEST(G1Ik, RoundTripSolvesAtLeast995Permille_WhenColdInDouble) {
  for (std::size_t side : {robots::kLeft, robots::kRight}) {
    const RoundTrip rt = round_trip<double>(side, scaled(100000), false, 41 + side);
    EXPECT_GE(rt.solved, rt.samples * 995 / 1000) << "side " << side;
    EXPECT_EQ(rt.out_of_limits, 0);
    EXPECT_LT(rt.max_position_error_m, 1e-9);
    EXPECT_LT(rt.max_orientation_error_rad, 1e-9);
  }
}

TEST(G1Ik, RoundTripSolvesAtLeast999Permille_WhenWarmInDouble) {
  const RoundTrip rt = round_trip<double>(robots::kRight, scaled(100000), true, 51);
  EXPECT_GE(rt.solved, rt.samples * 999 / 1000);
  EXPECT_EQ(rt.out_of_limits, 0);
  EXPECT_LT(rt.max_position_error_m, 1e-9);
  EXPECT_LT(rt.max_orientation_error_rad, 1e-9);
}

TEST(G1Ik, RoundTripMeetsFloatTolerance_WhenColdInFloat) {
  const RoundTrip rt = round_trip<float>(robots::kLeft, scaled(100000), false, 61);
  EXPECT_GE(rt.solved, rt.samples * 99 / 100);
  EXPECT_EQ(rt.out_of_limits, 0);
  EXPECT_LT(rt.max_position_error_m, 1e-4);
  EXPECT_LT(rt.max_orientation_error_rad, 1e-4);
}

template <class Path>
double follow(const G1ArmIk<double>& ik, std::array<double, 7> q, const Path& path, int steps,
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
    worst = std::max(worst, max_abs_diff(r.q, q) / (d.position_m + 0.2 * d.orientation_rad));
    q = r.q;
    prev = target;
  }
  return worst;
}

TEST(G1Ik, JointStepsStayProportional_AlongAStraightLine) {
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kG1Spec.home_q_rad[robots::kRight];
  const math::Pose<double> start = ik.chain().fk(home);
  const auto line = [&](double t) {
    math::Pose<double> p = start;
    p.translation += math::Vec3<double>(0.10, -0.05, 0.15) * t;
    return p;
  };
  int unsolved = 0;
  const double ratio = follow(ik, home, line, 1000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 40.0);  // rad per m; a branch flip is >= 1 rad in a 0.2 mm step
}

TEST(G1Ik, JointStepsStayProportional_AlongACircleWithTurningHand) {
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kG1Spec.home_q_rad[robots::kLeft];
  const math::Pose<double> start = ik.chain().fk(home);
  const auto circle = [&](double t) {
    const double a = 2.0 * M_PI * t;
    math::Pose<double> p = start;
    p.translation += math::Vec3<double>(0.08 * (std::cos(a) - 1.0), 0.0, 0.08 * std::sin(a));
    p.rotation = start.rotation * math::rot_x(0.4 * std::sin(a));
    return p;
  };
  int unsolved = 0;
  const double ratio = follow(ik, home, circle, 2000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 40.0);
}

TEST(G1Ik, StaysContinuous_ThroughANearlySingularWrist) {
  // Wrist pitch passes near +-pi/2, where wrist roll and yaw axes come close to parallel.
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kRight]);
  const std::array<double, 7> qa = {0.3, -0.4, 0.2, 0.8, 0.3, 1.0, 0.2};
  std::array<double, 7> qb = qa;
  qb[5] = 1.58;
  const auto path = [&](double t) {
    std::array<double, 7> q = qa;
    q[5] = qa[5] + t * (qb[5] - qa[5]);
    return ik.chain().fk(q);
  };
  int unsolved = 0;
  const double ratio = follow(ik, qa, path, 1000, unsolved);
  EXPECT_EQ(unsolved, 0);
  EXPECT_LT(ratio, 200.0);
}

TEST(G1Ik, ReportsOutOfReach_WhenTargetIsBeyondTheArm) {
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kG1Spec.home_q_rad[robots::kRight];
  math::Pose<double> target = ik.chain().fk(home);
  target.translation += math::Vec3<double>(1.0, 0.0, 0.0);
  const IkResult<double, 7> r = ik.solve(target, home);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
  EXPECT_LT(r.position_error_m, 1.0);  // moved toward the target
}

TEST(G1Ik, KeepsPreviousJoints_WhenTargetHasNaNOrBadRotation) {
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kLeft]);
  const std::array<double, 7> home = robots::kG1Spec.home_q_rad[robots::kLeft];
  math::Pose<double> target = ik.chain().fk(home);
  target.rotation(1, 1) = std::numeric_limits<double>::infinity();
  IkResult<double, 7> r = ik.solve(target, home);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_EQ(r.q, home);
  target = ik.chain().fk(home);
  target.rotation *= 0.9;
  r = ik.solve(target, home);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
}

TEST(G1Ik, ReturnsJointsInsideLimits_WhenSeedIsNaN) {
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kRight]);
  const math::Pose<double> target = ik.chain().fk(robots::kG1Spec.home_q_rad[robots::kRight]);
  std::array<double, 7> seed{};
  seed.fill(std::numeric_limits<double>::quiet_NaN());
  const IkResult<double, 7> r = ik.solve(target, seed);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

TEST(G1Ik, ModelIsTheNearestSrsArm_WithinTheDescribedOffsets) {
  // The model moves axes 1-3 and 5-7 onto their least-squares centres: the farthest axis is
  // the wrist's (pitch and yaw 46 mm apart), about 23 mm from the centre.
  const G1ArmIk<double> ik(robots::kG1Spec.arms[robots::kRight]);
  EXPECT_GT(ik.model().residual_m, 0.015);
  EXPECT_LT(ik.model().residual_m, 0.030);
}

TEST(G1Spec, LeftArmMirrorsTheRightArm) {
  // Mirroring y (and the signs of roll and yaw joints) maps one arm onto the other, to the
  // URDF's 0.01 mm asymmetry (0.10022 vs 0.10021 m).
  const ChainKinematics<double, 7> left(robots::kG1Spec.arms[robots::kLeft]);
  const ChainKinematics<double, 7> right(robots::kG1Spec.arms[robots::kRight]);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    std::array<double, 7> qr = random_joints(right, rng);
    std::array<double, 7> ql = qr;
    for (std::size_t j : {std::size_t{1}, std::size_t{2}, std::size_t{4}, std::size_t{6}}) {
      ql[j] = -qr[j];  // roll and yaw axes flip under the y mirror; pitch axes do not
    }
    if (!left.within_limits(ql)) {
      continue;
    }
    const math::Vec3<double> pr = right.fk(qr).translation;
    const math::Vec3<double> pl = left.fk(ql).translation;
    EXPECT_NEAR(pl.x(), pr.x(), 1e-4);
    EXPECT_NEAR(pl.y(), -pr.y(), 1e-4);
    EXPECT_NEAR(pl.z(), pr.z(), 1e-4);
  }
}

}  // namespace
}  // namespace teleop::kinematics
