// The profiles' arms against the robots' published descriptions (published_arms.hpp): a
// generic URDF chain evaluator, written here with Eigen alone (origin, then the rotation
// about the joint axis, joint by joint), against the FK every solver is checked against
// (ChainKinematics on the profile's ArmSpec), at 10,000 random configurations per arm
// uniform within the hard limits; and the profiles' limits against the descriptions'.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <span>

#include "firmware/kinematics/chain.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/published_arms.hpp"

namespace teleop::kinematics {
namespace {

using Iso = Eigen::Isometry3d;
using published::JointType;
using published::UrdfJoint;

constexpr int kSamples = 10000;  // per arm; the bar, so not scaled down under ASan
constexpr double kPi = 3.14159265358979323846;

Iso origin_of(const UrdfJoint& j) {
  Iso t = Iso::Identity();
  t.translation() = Eigen::Vector3d(j.xyz_m[0], j.xyz_m[1], j.xyz_m[2]);
  t.linear() = (Eigen::AngleAxisd(j.rpy_rad[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(j.rpy_rad[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(j.rpy_rad[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

/// The tool link in the mount link frame: each joint's origin, then (revolute) the rotation
/// by the next q about its axis.
Iso evaluate(std::span<const UrdfJoint> chain, const std::array<double, 7>& q) {
  Iso t = Iso::Identity();
  std::size_t k = 0;
  for (const UrdfJoint& j : chain) {
    t = t * origin_of(j);
    if (j.type == JointType::kRevolute) {
      const Eigen::Vector3d axis = Eigen::Vector3d(j.axis[0], j.axis[1], j.axis[2]).normalized();
      t = t * Eigen::AngleAxisd(q[k++], axis);
    }
  }
  EXPECT_EQ(k, q.size());
  return t;
}

/// The revolute joints of a chain, in order.
std::array<const UrdfJoint*, 7> revolutes(std::span<const UrdfJoint> chain) {
  std::array<const UrdfJoint*, 7> out{};
  std::size_t k = 0;
  for (const UrdfJoint& j : chain) {
    if (j.type == JointType::kRevolute) {
      EXPECT_LT(k, out.size()) << j.name;
      if (k < out.size()) {
        out[k] = &j;
      }
      ++k;
    }
  }
  EXPECT_EQ(k, out.size());
  return out;
}

/// Angle of a^T b [rad], accurate near 0 (atan2 of the skew and symmetric parts).
double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = a.transpose() * b;
  const Eigen::Vector3d v(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  return std::atan2(v.norm(), d.trace() - 1.0);
}

Iso rpy_only(double r, double p, double y) {
  return origin_of(
      {"", JointType::kFixed, {0, 0, 0}, {r, p, y}, {0, 0, 0}, 0, 0, 0, 0, false, 0, 0});
}

// The documented tool-frame choices (docs/robots.md), as the frame the profile calls its
// tool in the published tool link's frame:
// TIAGo: gripper_<side>_grasping_frame with its rpy (-1.5708, 1.5708, 0) taken as the
// exact (-pi/2, pi/2, 0) it stands for (a constant 5.2 microrad rotation, no offset).
Iso tiago_tool_choice() {
  return rpy_only(-1.5708, 1.5708, 0).inverse() * rpy_only(-kPi / 2, kPi / 2, 0);
}
// G1: the grasp point 0.05 m beyond <side>_rubber_hand along its x, same orientation.
Iso g1_tool_choice() {
  Iso t = Iso::Identity();
  t.translation() = Eigen::Vector3d(0.05, 0, 0);
  return t;
}

struct FkDifference {
  double position_m = 0.0;
  double rotation_rad = 0.0;
};

/// Largest difference between the profile's FK and the published chain (then the tool
/// choice) over kSamples configurations uniform within the published hard limits.
FkDifference worst_fk_difference(const robots::ArmSpec& arm, std::span<const UrdfJoint> chain,
                                 const Iso& tool_choice, std::uint64_t seed) {
  const ChainKinematics<double, 7> fk(arm);
  const auto joints = revolutes(chain);
  std::mt19937_64 rng(seed);
  FkDifference worst;
  for (int n = 0; n < kSamples; ++n) {
    std::array<double, 7> q{};
    for (std::size_t i = 0; i < 7; ++i) {
      std::uniform_real_distribution<double> u(joints[i]->lower_rad, joints[i]->upper_rad);
      q[i] = u(rng);
    }
    const math::Pose<double> a = fk.fk(q);
    const Iso b = evaluate(chain, q) * tool_choice;
    worst.position_m = std::max(worst.position_m, (a.translation - b.translation()).norm());
    worst.rotation_rad = std::max(worst.rotation_rad, angle_between(a.rotation, b.linear()));
  }
  return worst;
}

void expect_fk_matches(const char* label, const robots::ArmSpec& arm,
                       std::span<const UrdfJoint> chain, const Iso& tool_choice,
                       std::uint64_t seed) {
  const FkDifference d = worst_fk_difference(arm, chain, tool_choice, seed);
  std::printf("[ published %s ] worst over %d: %.3g m, %.3g rad\n", label, kSamples, d.position_m,
              d.rotation_rad);
  EXPECT_LE(d.position_m, 1e-9) << label;
  EXPECT_LE(d.rotation_rad, 1e-9) << label;
}

TEST(PublishedArms, TiagoProfileFk_EqualsTheDescription) {
  expect_fk_matches("tiago left", robots::kTiagoSpec.arms[robots::kLeft],
                    published::kTiagoLeft.joints, tiago_tool_choice(), 11);
  expect_fk_matches("tiago right", robots::kTiagoSpec.arms[robots::kRight],
                    published::kTiagoRight.joints, tiago_tool_choice(), 12);
}

TEST(PublishedArms, G1ProfileFk_EqualsTheDescription) {
  expect_fk_matches("g1 left", robots::kG1Spec.arms[robots::kLeft], published::kG1Left.joints,
                    g1_tool_choice(), 21);
  expect_fk_matches("g1 right", robots::kG1Spec.arms[robots::kRight], published::kG1Right.joints,
                    g1_tool_choice(), 22);
}

TEST(PublishedArms, TiagoToolChoice_IsTheRoundingOfTheGraspingFrame) {
  // The choice moves nothing and turns the frame by the rounding of pi/2 to 1.5708 alone.
  const Iso c = tiago_tool_choice();
  EXPECT_EQ(c.translation().norm(), 0.0);
  const double angle = angle_between(Eigen::Matrix3d::Identity(), c.linear());
  EXPECT_GT(angle, 5.1e-6);
  EXPECT_LT(angle, 5.3e-6);
}

void expect_limits_match(const char* label, const robots::ArmSpec& arm,
                         std::span<const UrdfJoint> chain) {
  const auto joints = revolutes(chain);
  for (std::size_t i = 0; i < 7; ++i) {
    const JointSpec& p = arm.joints[i];
    const UrdfJoint& u = *joints[i];
    // Hard limits and speeds bit for bit: the profile writes the same expressions.
    EXPECT_EQ(p.lower_rad, u.lower_rad) << label << " " << u.name;
    EXPECT_EQ(p.upper_rad, u.upper_rad) << label << " " << u.name;
    EXPECT_EQ(p.max_velocity_radps, u.velocity_radps) << label << " " << u.name;
    EXPECT_EQ(p.axis, u.axis) << label << " " << u.name;
    if (u.has_safety_controller) {
      // TIAGo: the profile's soft limits are the description's safety_controller limits.
      EXPECT_DOUBLE_EQ(p.soft_lower_rad(), u.soft_lower_rad) << label << " " << u.name;
      EXPECT_DOUBLE_EQ(p.soft_upper_rad(), u.soft_upper_rad) << label << " " << u.name;
    } else {
      // G1 has none: the profile's margin is its own choice, inside the hard limits.
      EXPECT_GT(p.soft_margin_rad, 0.0) << label << " " << u.name;
      EXPECT_LT(p.soft_lower_rad(), p.soft_upper_rad()) << label << " " << u.name;
    }
  }
}

TEST(PublishedArms, ProfileLimits_EqualTheDescription) {
  expect_limits_match("tiago left", robots::kTiagoSpec.arms[robots::kLeft],
                      published::kTiagoLeft.joints);
  expect_limits_match("tiago right", robots::kTiagoSpec.arms[robots::kRight],
                      published::kTiagoRight.joints);
  expect_limits_match("g1 left", robots::kG1Spec.arms[robots::kLeft], published::kG1Left.joints);
  expect_limits_match("g1 right", robots::kG1Spec.arms[robots::kRight], published::kG1Right.joints);
}

TEST(PublishedArms, Evaluator_ReproducesTheDescriptionsZeroPose) {
  // Independent figures of the zero pose, worked out from the descriptions by hand: both
  // TIAGo arms stretch sideways, the left 3 mm further forward (arm_3's unreflected z
  // offset); the G1's rubber hands sit 10 microm apart in |y| (0.10022 vs 0.10021).
  const std::array<double, 7> zero{};
  const Eigen::Vector3d tl = evaluate(published::kTiagoLeft.joints, zero).translation();
  const Eigen::Vector3d tr = evaluate(published::kTiagoRight.joints, zero).translation();
  EXPECT_LT((tl - Eigen::Vector3d(0.00756, 1.145075, -0.202)).norm(), 1e-12);
  EXPECT_LT((tr - Eigen::Vector3d(0.00456, -1.145075, -0.202)).norm(), 1e-12);
  const Eigen::Vector3d gl = evaluate(published::kG1Left.joints, zero).translation();
  const Eigen::Vector3d gr = evaluate(published::kG1Right.joints, zero).translation();
  EXPECT_NEAR(gl.x(), gr.x(), 1e-12);
  EXPECT_NEAR(gl.z(), gr.z(), 1e-12);
  EXPECT_NEAR(gl.y() + gr.y(), 0.00001, 1e-12);
}

}  // namespace
}  // namespace teleop::kinematics
