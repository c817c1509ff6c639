// Independent oracle for the chain FK: the product of exponentials built from the screw axes
// at q = 0, with its own URDF rpy and Rodrigues (Eigen's AngleAxis), against
// ChainKinematics' link-by-link composition, for every arm of every robot.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "firmware/kinematics/chain.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using Iso = Eigen::Isometry3d;

Iso origin_to_iso(const math::OriginSpec& o) {
  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), written with Eigen's own AngleAxis.
  Iso t = Iso::Identity();
  t.linear() = (Eigen::AngleAxisd(o.rpy_rad[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(o.rpy_rad[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(o.rpy_rad[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(o.xyz_m[0], o.xyz_m[1], o.xyz_m[2]);
  return t;
}

// Screw axes (unit direction w, point p on the axis) at q = 0 and the tool pose M at q = 0.
struct Screws {
  std::array<Eigen::Vector3d, 7> w;
  std::array<Eigen::Vector3d, 7> p;
  Iso m;
};

Screws screws_of(const robots::ArmSpec& arm) {
  Screws s;
  Iso t = Iso::Identity();
  for (std::size_t i = 0; i < 7; ++i) {
    t = t * origin_to_iso(arm.joints[i].origin);
    const Eigen::Vector3d a(arm.joints[i].axis[0], arm.joints[i].axis[1], arm.joints[i].axis[2]);
    s.w[i] = (t.linear() * a).normalized();
    s.p[i] = t.translation();
  }
  s.m = t * origin_to_iso(arm.tool);
  return s;
}

// T(q) = exp([xi_1] q_1) ... exp([xi_7] q_7) M, with exp of a pure rotation about the line
// (w, p): [R, (I - R) p].
Iso poe(const Screws& s, const std::array<double, 7>& q) {
  Iso t = Iso::Identity();
  for (std::size_t i = 0; i < 7; ++i) {
    Iso e = Iso::Identity();
    e.linear() = Eigen::AngleAxisd(q[i], s.w[i]).toRotationMatrix();
    e.translation() = (Eigen::Matrix3d::Identity() - e.linear()) * s.p[i];
    t = t * e;
  }
  return t * s.m;
}

void expect_fk_matches_poe(const robots::RobotSpec& robot, std::uint64_t seed) {
  for (std::size_t side : {robots::kLeft, robots::kRight}) {
    const ChainKinematics<double, 7> chain(robot.arms[side]);
    const ChainKinematics<float, 7> chain_f(robot.arms[side]);
    const Screws s = screws_of(robot.arms[side]);
    std::mt19937_64 rng(seed + side);
    double worst_p = 0.0;
    double worst_r = 0.0;
    double worst_float = 0.0;
    for (int i = 0; i < testing::scaled(20000); ++i) {
      const std::array<double, 7> q = testing::random_joints(chain, rng);
      const math::Pose<double> a = chain.fk(q);
      const Iso b = poe(s, q);
      worst_p = std::max(worst_p, (a.translation - b.translation()).norm());
      worst_r = std::max(worst_r, (a.rotation - b.linear()).cwiseAbs().maxCoeff());
      const math::Pose<float> af = chain_f.fk(testing::cast_joints<float>(q));
      worst_float = std::max(worst_float, (af.translation.cast<double>() - a.translation).norm());
    }
    EXPECT_LT(worst_p, 1e-12) << robot.name << " side " << side;
    EXPECT_LT(worst_r, 1e-12) << robot.name << " side " << side;
    EXPECT_LT(worst_float, 1e-5) << robot.name << " side " << side;
  }
}

TEST(FkOracle, ChainMatchesProductOfExponentials_ForTiagoArms) {
  expect_fk_matches_poe(robots::kTiagoSpec, 100);
}

TEST(FkOracle, ChainMatchesProductOfExponentials_ForSrsArms) {
  expect_fk_matches_poe(robots::kSrsSpec, 200);
}

TEST(FkOracle, ChainMatchesProductOfExponentials_ForG1Arms) {
  expect_fk_matches_poe(robots::kG1Spec, 300);
}

TEST(FkOracle, FramesAgreeWithFk_ForEveryRobot) {
  for (const robots::RobotSpec* r : {&robots::kTiagoSpec, &robots::kSrsSpec, &robots::kG1Spec}) {
    const ChainKinematics<double, 7> chain(r->arms[robots::kLeft]);
    std::array<math::Pose<double>, 8> f{};
    const std::array<double, 7> q = r->home_q_rad[robots::kLeft];
    chain.frames(q, f);
    EXPECT_LT((f[7].translation - chain.fk(q).translation).norm(), 1e-15) << r->name;
  }
}

TEST(FkOracle, SrsReferenceHasTheIiwa14LinkLengths) {
  // Shoulder-elbow 0.42, elbow-wrist 0.40, wrist-flange 0.126 (+ 0.10 tool), whatever q.
  const ChainKinematics<double, 7> chain(robots::kSrsSpec.arms[robots::kRight]);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    std::array<math::Pose<double>, 8> f{};
    chain.frames(testing::random_joints(chain, rng), f);
    EXPECT_NEAR((f[3].translation - f[1].translation).norm(), 0.42, 1e-12);
    EXPECT_NEAR((f[5].translation - f[3].translation).norm(), 0.40, 1e-12);
    EXPECT_NEAR((f[7].translation - f[5].translation).norm(), 0.226, 1e-12);
    EXPECT_NEAR((f[1].translation - f[0].translation).norm(), 0.36, 1e-12);
  }
}

}  // namespace
}  // namespace teleop::kinematics
