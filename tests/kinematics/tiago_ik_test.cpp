// TIAGo profile data and the analytic TIAGo arm IK: FK/IK round trips on random
// in-limit configurations for both arms in double and float, continuity along target paths,
// and the statuses and outputs for unreachable, NaN and degenerate targets.

#include "firmware/kinematics/tiago_ik.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>

#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using robots::kLeft;
using robots::kRight;
using robots::kTiagoSpec;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Loop sizes scale with TELEOP_TEST_SCALE (the ASan preset sets 0.1).
using testing::scaled;

math::Pose<double> origin(double x, double y, double z, double r, double p, double yaw) {
  return math::pose_from_origin<double>({{x, y, z}, {r * kDeg, p * kDeg, yaw * kDeg}});
}

double pose_distance(const math::Pose<double>& a, const math::Pose<double>& b) {
  return (a.translation - b.translation).norm() + (a.rotation - b.rotation).norm();
}

TEST(TiagoProfile, ToolTransform_EqualsTheComposedUrdfChain) {
  // arm_7_link -> arm_tool_link -> wrist_ft_link -> wrist_ft_tool_link -> gripper_link ->
  // gripper_grasping_frame, as the xacros give them (reflect = 1 right, -1 left; only
  // arm_tool_joint depends on it), with the grasping frame's 1.5708 read as 90 deg.
  for (const std::size_t side : {kLeft, kRight}) {
    const double r = side == kRight ? 1.0 : -1.0;
    const math::Pose<double> composed =
        origin(0, 0, 0.046 * r, 90, -90 * r, 180) * origin(0.0157 * 0.5, 0, 0, 90, 0, 90) *
        origin(0, 0, 0.0157 * 0.5 + 0.00975 * 0.5, -90, -90, 0) * origin(0.01, 0, 0, 90, 90, -90) *
        origin(0, 0, -0.13, -90, 90, 0);
    const auto tool = math::pose_from_origin<double>(kTiagoSpec.arms[side].tool);
    EXPECT_LT(pose_distance(composed, tool), 1e-12) << "side " << side;
  }
  EXPECT_NEAR(robots::tiago_detail::kGraspOffsetM, 0.206575, 1e-12);
}

TEST(TiagoProfile, Arms_AreMirrorImagesButForArm3sOffset_AtEqualJoints) {
  // What the description has: reflect mirrors every origin but arm_3's z = -0.0015, which
  // is the same on both arms. So at equal joints the left arm's frames are the mirror
  // images (M = diag(1, -1, 1)) of the right's, up to axis flips, and from joint 3 outward
  // every point of the left arm sits 2 x 0.0015 m = 3 mm from the mirror image, along
  // -axis 2 (the z of arm_left_2_link, which only q1 turns): forward at q = 0.
  const ChainKinematics<double, 7> left(kTiagoSpec.arms[kLeft]);
  const ChainKinematics<double, 7> right(kTiagoSpec.arms[kRight]);
  const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
  std::mt19937_64 rng(7);
  for (int n = 0; n < 1000; ++n) {
    const auto q = n == 0 ? std::array<double, 7>{} : testing::random_joints(right, rng);
    std::array<math::Pose<double>, 8> fl{};
    std::array<math::Pose<double>, 8> fr{};
    left.frames(q, fl);
    right.frames(q, fr);
    const Eigen::Vector3d offset = -0.003 * fl[1].rotation.col(2);
    for (std::size_t i = 0; i < 8; ++i) {
      const Eigen::Vector3d expected = i < 2 ? Eigen::Vector3d::Zero() : offset;
      EXPECT_LT((fl[i].translation - m * fr[i].translation - expected).norm(), 1e-12)
          << "frame " << i;
      // Rotations: the mirror image, each column up to its sign (the axes flip).
      const Eigen::Matrix3d d = (m * fr[i].rotation * m).transpose() * fl[i].rotation;
      EXPECT_LT((d.cwiseAbs() - Eigen::Matrix3d::Identity()).norm(), 1e-12) << "frame " << i;
    }
    // The grasping frame is the exact mirror image.
    EXPECT_LT((fl[7].rotation - m * fr[7].rotation * m).norm(), 1e-12);
    if (n == 0) {
      EXPECT_LT((offset - Eigen::Vector3d(0.003, 0, 0)).norm(), 1e-15);
    }
  }
}

/// Distance between two lines p_a + s h_a and p_b + t h_b (unit h) [m].
double line_distance(const Eigen::Vector3d& pa, const Eigen::Vector3d& ha,
                     const Eigen::Vector3d& pb, const Eigen::Vector3d& hb) {
  const Eigen::Vector3d n = ha.cross(hb);
  if (n.norm() < 1e-12) {
    return (pb - pa).cross(ha).norm();
  }
  return std::abs((pb - pa).dot(n)) / n.norm();
}

TEST(TiagoProfile, Geometry_MatchesTheDescription) {
  // ROBOTS.md, geometry at q = 0: axis 1 to axis 2 0.125 m; axes 2-3 and 5-6-7 intersect;
  // shoulder point to elbow axis 0.3121 m, elbow axis to wrist centre 0.3126 m; wrist
  // centre to grasping point 0.206575 m (docs/robots.md).
  for (const std::size_t side : {kLeft, kRight}) {
    const ChainKinematics<double, 7> chain(kTiagoSpec.arms[side]);
    const auto g = tiago_ik_detail::make_geometry(chain);
    EXPECT_NEAR(line_distance(g.p[0], g.h[0], g.p[1], g.h[1]), 0.125, 1e-12);
    EXPECT_LT(line_distance(g.p[1], g.h[1], g.p[2], g.h[2]), 1e-12);
    EXPECT_LT(line_distance(g.p[4], g.h[4], g.p[5], g.h[5]), 1e-12);
    EXPECT_LT((g.wrist - g.p[6]).cross(g.h[6]).norm(), 1e-12);  // axis 7 through w too
    EXPECT_NEAR(line_distance(g.p[2], g.h[2], g.p[3], g.h[3]), 0.02, 1e-12);
    EXPECT_NEAR(line_distance(g.p[3], g.h[3], g.p[4], g.h[4]), 0.02, 1e-12);
    EXPECT_NEAR((g.shoulder - g.p[3]).cross(g.h[3]).norm(), 0.3121, 5e-4);
    EXPECT_NEAR((g.wrist - g.p[3]).cross(g.h[3]).norm(), 0.3126, 5e-4);
    EXPECT_NEAR(g.tool_from_wrist.norm(), 0.206575, 1e-12);
    EXPECT_NEAR(chain.lower(0), -67.5 * kDeg + 0.07, 1e-12);
    EXPECT_NEAR(chain.upper(2), 225.0 * kDeg - 0.07, 1e-12);
    EXPECT_NEAR(chain.upper(5), 81.0 * kDeg - 0.02, 1e-12);
  }
}

TEST(TiagoProfile, HomePose_IsWellInsideTheSoftLimits) {
  for (const std::size_t side : {kLeft, kRight}) {
    const ChainKinematics<double, 7> chain(kTiagoSpec.arms[side]);
    for (std::size_t i = 0; i < 7; ++i) {
      const double q = kTiagoSpec.home_q_rad[side][i];
      EXPECT_GE(q - chain.lower(i), 0.25) << "joint " << i + 1;
      EXPECT_GE(chain.upper(i) - q, 0.25) << "joint " << i + 1;
    }
    // The grasping point is in front of the torso and below the shoulder.
    const auto home = chain.fk(kTiagoSpec.home_q_rad[side]);
    EXPECT_GT(home.translation.x(), 0.25);
    EXPECT_LT(home.translation.z(), 0.0);
  }
}

/// Round trip: FK of random in-limit joints, solved cold (seed = mid-range).
template <class S>
void round_trip(std::size_t side, int count, double pos_tol, double rot_tol, double min_rate) {
  const TiagoArmIk<S> ik(kTiagoSpec.arms[side]);
  std::mt19937_64 rng(1234 + side);
  int solved = 0;
  double worst_p = 0.0;
  double worst_r = 0.0;
  for (int n = 0; n < count; ++n) {
    const auto q = testing::random_joints(ik.chain(), rng);
    const math::Pose<S> target = ik.chain().fk(q);
    const IkResult<S, 7> r = ik.solve(target, ik.mid_range());
    ASSERT_TRUE(ik.chain().within_limits(r.q)) << "sample " << n;
    if (r.status == IkStatus::kSolved) {
      ++solved;
      double pe = 0.0;
      double re = 0.0;
      {
        S p{};
        S o{};
        pose_error(ik.chain(), r.q, target, p, o);
        pe = math::to_double(p);
        re = math::to_double(o);
      }
      worst_p = std::max(worst_p, pe);
      worst_r = std::max(worst_r, re);
    }
  }
  const double rate = static_cast<double>(solved) / count;
  std::printf("[ tiago %s %s ] solved %d / %d (%.5f), worst %.3g m %.3g rad\n",
              side == kLeft ? "left" : "right", sizeof(S) == 8 ? "double" : "float", solved, count,
              rate, worst_p, worst_r);
  EXPECT_GE(rate, min_rate);
  EXPECT_LT(worst_p, pos_tol);
  EXPECT_LT(worst_r, rot_tol);
}

TEST(TiagoIk, RoundTrip_SolvesRandomConfigurations_WhenDoubleRightArm) {
  round_trip<double>(kRight, scaled(100000), 1e-9, 1e-9, 0.999);
}

TEST(TiagoIk, RoundTrip_SolvesRandomConfigurations_WhenDoubleLeftArm) {
  round_trip<double>(kLeft, scaled(100000), 1e-9, 1e-9, 0.999);
}

TEST(TiagoIk, RoundTrip_SolvesRandomConfigurations_WhenFloatRightArm) {
  round_trip<float>(kRight, scaled(20000), 1e-4, 1e-4, 0.995);
}

TEST(TiagoIk, RoundTrip_SolvesRandomConfigurations_WhenFloatLeftArm) {
  round_trip<float>(kLeft, scaled(20000), 1e-4, 1e-4, 0.995);
}

TEST(TiagoIk, EvaluationBudget_BoundsTheSearch_AndKeepsStatusesAndLimits) {
  // The defaults: float/double never bind the budget; fixed point bounds its fallbacks.
  EXPECT_GE(default_tiago_ik_config<double>().max_evaluations, 4096);
  EXPECT_LT(default_tiago_ik_config<math::Q16_16>().max_evaluations, 200);
  // A tiny budget: the cold scan stops after a few q1 samples, yet every answer is in the
  // limits and has a search status; most random targets are still solved, and the
  // unbudgeted solver solves at least as many.
  TiagoIkConfig tight{};
  tight.max_evaluations = 24;
  tight.dls_iterations = 4;
  const TiagoArmIk<double> budgeted(kTiagoSpec.arms[kRight], tight);
  const TiagoArmIk<double> full(kTiagoSpec.arms[kRight]);
  std::mt19937_64 rng(99);
  int solved_budget = 0;
  int solved_full = 0;
  const int n = scaled(2000);
  for (int i = 0; i < n; ++i) {
    const auto q = testing::random_joints(full.chain(), rng);
    const auto target = full.chain().fk(q);
    const auto rb = budgeted.solve(target, budgeted.mid_range());
    const auto rf = full.solve(target, full.mid_range());
    ASSERT_TRUE(budgeted.chain().within_limits(rb.q)) << i;
    ASSERT_NE(rb.status, IkStatus::kInvalidInput) << i;
    solved_budget += rb.status == IkStatus::kSolved ? 1 : 0;
    solved_full += rf.status == IkStatus::kSolved ? 1 : 0;
  }
  EXPECT_GE(solved_full, solved_budget);
  EXPECT_GT(solved_budget, n * 8 / 10);
  std::printf("[ tiago budget 24 ] solved %d / %d (unbudgeted %d)\n", solved_budget, n,
              solved_full);
}

TEST(TiagoIk, WarmSolve_ReturnsThePreviousJoints_WhenTargetIsTheirPose) {
  // A still target at q_prev's own pose gives q_prev back, unless q_prev is within the 5 mrad
  // band of a limit or the reach boundary (then q1 moves it out once: see the next test);
  // either way a second solve from the answer returns the answer (no drift).
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  std::mt19937_64 rng(99);
  int same = 0;
  const int count = 1000;
  for (int n = 0; n < count; ++n) {
    const auto q = testing::random_joints(ik.chain(), rng);
    const auto target = ik.chain().fk(q);
    const auto a = ik.solve(target, q);
    ASSERT_EQ(a.status, IkStatus::kSolved);
    bool equal = true;
    for (std::size_t i = 0; i < 7; ++i) {
      equal = equal && std::abs(a.q[i] - q[i]) < 1e-7;
    }
    same += equal ? 1 : 0;
    const auto b = ik.solve(target, a.q);
    ASSERT_EQ(b.status, IkStatus::kSolved);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_NEAR(b.q[i], a.q[i], 1e-7) << "joint " << i + 1 << " sample " << n;
    }
  }
  EXPECT_GT(same, count * 9 / 10);
}

TEST(TiagoIk, WarmSolve_MovesOutOfTheLimitBand_WhenTargetIsStill) {
  // A still target whose joints sit inside the 5 mrad band of a limit: q1 moves the arm out
  // of the band once (bounded by the local search), then the answer stays put.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  auto q = kTiagoSpec.home_q_rad[kRight];
  q[3] = ik.chain().upper(3) - 0.002;  // elbow 2 mrad from its limit
  const auto target = ik.chain().fk(q);
  const auto a = ik.solve(target, q);
  ASSERT_EQ(a.status, IkStatus::kSolved);
  EXPECT_GT(ik.chain().upper(3) - a.q[3], 0.002);
  const auto b = ik.solve(target, a.q);
  ASSERT_EQ(b.status, IkStatus::kSolved);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_NEAR(b.q[i], a.q[i], 1e-9) << "joint " << i + 1;
  }
}

TEST(TiagoIk, RateLimitedFollower_GetsNoAlternatingAnswers) {
  // The control loop feeds back its rate-limited command, not the IK answer. Along a steady
  // 0.2 m/s, 0.4 rad/s target motion the answers must not zig-zag tick to tick.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const std::array<double, 7> vmax{1.95, 1.95, 2.35, 2.35, 1.95, 1.76, 1.76};
  auto q = kTiagoSpec.home_q_rad[kRight];
  const auto start = ik.chain().fk(q);
  std::array<double, 7> prev_answer = q;
  std::array<double, 7> prev_delta{};
  int zigzags = 0;
  for (int k = 0; k < 2000; ++k) {
    const double s = std::min(k * 0.0004, 0.35);
    math::Pose<double> target = start;
    target.translation += Eigen::Vector3d(0.5, 0.3, -0.6).normalized() * s;
    target.rotation = start.rotation * math::rot_z(std::min(k * 0.0008, 0.8));
    const auto r = ik.solve(target, q);
    ASSERT_EQ(r.status, IkStatus::kSolved) << "tick " << k;
    for (std::size_t i = 0; i < 7; ++i) {
      const double d = r.q[i] - prev_answer[i];
      if (std::abs(d) > 0.01 && std::abs(prev_delta[i]) > 0.01 && d * prev_delta[i] < 0.0) {
        ++zigzags;
      }
      prev_delta[i] = d;
      const double step = vmax[i] * 0.002;  // 500 Hz
      q[i] = std::clamp(q[i] + std::clamp(r.q[i] - q[i], -step, step), ik.chain().lower(i),
                        ik.chain().upper(i));
    }
    prev_answer = r.q;
  }
  EXPECT_EQ(zigzags, 0);
}

/// Walks a target path with warm starts; checks every step is solved and continuous.
/// max_ratio bounds |dq|_inf against the target step (|dp| + 0.2 m * |dR| as a length).
/// A branch flip moves joints by ~1-3 rad in one step; 60 rad/m over 1 mm steps (0.06 rad)
/// catches every flip. The paths stay inside the in-limit workspace around home: near its
/// edge a limit-bound joint can force fast motion (docs/ik_tiago.md, known limitations).
void walk(const TiagoArmIk<double>& ik, const std::array<double, 7>& q0,
          const std::function<math::Pose<double>(double)>& path, int steps, double max_ratio,
          double& worst_ratio) {
  std::array<double, 7> q = q0;
  math::Pose<double> prev = path(0.0);
  worst_ratio = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const math::Pose<double> target = path(static_cast<double>(i) / steps);
    const auto r = ik.solve(target, q);
    ASSERT_EQ(r.status, IkStatus::kSolved) << "step " << i;
    ASSERT_TRUE(ik.chain().within_limits(r.q));
    double dq = 0.0;
    for (std::size_t j = 0; j < 7; ++j) {
      dq = std::max(dq, std::abs(r.q[j] - q[j]));
    }
    const double dx = (target.translation - prev.translation).norm() +
                      0.2 * math::rotation_angle_between(prev.rotation, target.rotation);
    worst_ratio = std::max(worst_ratio, dq / dx);
    ASSERT_LT(dq / dx, max_ratio) << "step " << i << " dq " << dq << " dx " << dx << " q " << q[0]
                                  << " " << q[1] << " " << q[2] << " " << q[3] << " " << q[4] << " "
                                  << q[5] << " " << q[6] << " -> " << r.q[0] << " " << r.q[1] << " "
                                  << r.q[2] << " " << r.q[3] << " " << r.q[4] << " " << r.q[5]
                                  << " " << r.q[6];
    q = r.q;
    prev = target;
  }
}

TEST(TiagoIk, Continuity_JointStepsBounded_AlongLinesFromHome) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  const math::Pose<double> home = ik.chain().fk(home_q);
  const std::array<Eigen::Vector3d, 6> dirs{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                            Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0),
                                            Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)};
  for (const auto& d : dirs) {
    double worst = 0.0;
    // 0.1 m in 1 mm steps (a fast hand at 500 Hz moves about 1 mm per tick), all inside
    // the in-limit workspace around home.
    walk(
        ik, home_q,
        [&](double s) {
          math::Pose<double> p = home;
          p.translation += d * (0.1 * s);
          return p;
        },
        100, 60.0, worst);
    std::printf("[ line %+.0f %+.0f %+.0f ] worst |dq|/|dx| = %.2f rad/m\n", d.x(), d.y(), d.z(),
                worst);
  }
}

TEST(TiagoIk, Continuity_JointStepsBounded_AlongCirclesWithRotation) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  const math::Pose<double> home = ik.chain().fk(home_q);
  double worst = 0.0;
  walk(
      ik, home_q,
      [&](double s) {
        const double a = 2.0 * 3.14159265358979323846 * s;
        math::Pose<double> p = home;
        p.translation += Eigen::Vector3d(0, 0.05 * std::sin(a), 0.05 * (std::cos(a) - 1.0));
        p.rotation = home.rotation * math::rot_x(0.3 * std::sin(a));
        return p;
      },
      1000, 60.0, worst);
  std::printf("[ circle ] worst |dq|/|dx| = %.2f rad/m\n", worst);
}

TEST(TiagoIk, Continuity_NoBranchFlip_ThroughNearWristSingularity) {
  // q6 passes close to 0, where axes 5 and 7 line up: q5 and q7 may turn fast but stay
  // continuous and the path is solved throughout.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  std::array<double, 7> q0 = kTiagoSpec.home_q_rad[kRight];
  q0[4] = 0.3;
  q0[5] = 0.4;
  std::array<double, 7> q1 = q0;
  q1[5] = -0.4;
  q1[4] = 0.35;
  double worst = 0.0;
  walk(
      ik, q0,
      [&](double s) {
        std::array<double, 7> q{};
        for (std::size_t i = 0; i < 7; ++i) {
          q[i] = q0[i] + s * (q1[i] - q0[i]);
        }
        return ik.chain().fk(q);
      },
      400, 200.0, worst);
  std::printf("[ wrist singular ] worst |dq|/|dx| = %.2f rad/m\n", worst);
}

TEST(TiagoIk, Continuity_StaysSolved_WhileStretchingToFullReach) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  std::array<double, 7> far = home_q;
  far[3] = 0.0;  // elbow straight: the elbow singularity
  double worst = 0.0;
  walk(
      ik, home_q,
      [&](double s) {
        std::array<double, 7> q{};
        for (std::size_t i = 0; i < 7; ++i) {
          q[i] = home_q[i] + s * (far[i] - home_q[i]);
        }
        return ik.chain().fk(q);
      },
      300, 1e9, worst);
}

TEST(TiagoIk, OutOfReach_ReturnsNearestReachablePose) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  math::Pose<double> target = ik.chain().fk(home_q);
  target.translation = Eigen::Vector3d(1.6, -0.3, -0.2);  // 1.6 m ahead: far out of reach
  const auto r = ik.solve(target, home_q);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
  // Nearest: the arm is stretched toward the target, about 1.6 m minus its ~0.95 m reach
  // from torso_lift_link (q1 swings the shoulder point 0.125 m forward).
  EXPECT_LT(r.position_error_m, 0.75);
  EXPECT_GT(r.position_error_m, 0.5);
  const auto p = ik.chain().fk(r.q).translation;
  EXPECT_GT(p.x(), 0.7);
}

TEST(TiagoIk, UnreachableOrientation_ReturnsNearestWithinLimits) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  math::Pose<double> target = ik.chain().fk(home_q);
  // Close to the torso and pointing back into it: no in-limit posture reaches it.
  target.translation = Eigen::Vector3d(0.05, -0.2, -0.25);
  target.rotation = math::rot_z(3.14159265358979323846) * target.rotation;
  const auto r = ik.solve(target, home_q);
  EXPECT_NE(r.status, IkStatus::kSolved);
  EXPECT_NE(r.status, IkStatus::kInvalidInput);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

TEST(TiagoIk, InvalidInput_KeepsThePreviousJoints_WhenTargetHasNaN) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  math::Pose<double> target = ik.chain().fk(home_q);
  target.translation.y() = std::numeric_limits<double>::quiet_NaN();
  const auto r = ik.solve(target, home_q);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_EQ(r.q, home_q);
  target = ik.chain().fk(home_q);
  target.rotation(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ik.solve(target, home_q).status, IkStatus::kInvalidInput);
}

TEST(TiagoIk, InvalidInput_WhenRotationIsNotOrthonormal) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  math::Pose<double> target = ik.chain().fk(home_q);
  target.rotation *= 1.1;  // scaled
  EXPECT_EQ(ik.solve(target, home_q).status, IkStatus::kInvalidInput);
  target = ik.chain().fk(home_q);
  target.rotation.col(2) = -target.rotation.col(2);  // a reflection
  EXPECT_EQ(ik.solve(target, home_q).status, IkStatus::kInvalidInput);
  target.rotation = Eigen::Matrix3d::Zero();
  EXPECT_EQ(ik.solve(target, home_q).status, IkStatus::kInvalidInput);
}

TEST(TiagoIk, InvalidInput_ClampsPreviousJointsIntoLimits) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  math::Pose<double> target;
  target.translation.x() = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 7> q_prev{};
  q_prev.fill(10.0);
  q_prev[3] = std::numeric_limits<double>::quiet_NaN();
  const auto r = ik.solve(target, q_prev);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
  EXPECT_DOUBLE_EQ(r.q[0], ik.chain().upper(0));
}

TEST(TiagoIk, NonFinitePreviousJoints_StillSolveAValidTarget) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  std::array<double, 7> q_prev{};
  q_prev.fill(std::numeric_limits<double>::quiet_NaN());
  const auto r = ik.solve(ik.chain().fk(home_q), q_prev);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

TEST(TiagoIk, SlightlyNonOrthonormalRotation_IsSolved) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto home_q = kTiagoSpec.home_q_rad[kRight];
  math::Pose<double> target = ik.chain().fk(home_q);
  target.rotation(0, 1) += 1e-5;  // float-rounding-sized error from a VR pipeline
  const auto r = ik.solve(target, home_q);
  EXPECT_EQ(r.status, IkStatus::kSolved);
}

TEST(TiagoIk, DegenerateTargets_AtSingularConfigurations_AreSolved) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  std::array<double, 7> q = kTiagoSpec.home_q_rad[kRight];
  q[5] = 0.0;  // wrist singular: axes 5 and 7 aligned
  auto r = ik.solve(ik.chain().fk(q), q);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_NEAR(r.q[4], q[4], 1e-9);  // the free angle is resolved by continuity
  r = ik.solve(ik.chain().fk(q), ik.mid_range());
  EXPECT_EQ(r.status, IkStatus::kSolved);
  q = kTiagoSpec.home_q_rad[kRight];
  q[3] = 0.0;  // elbow straight
  r = ik.solve(ik.chain().fk(q), ik.mid_range());
  EXPECT_EQ(r.status, IkStatus::kSolved);
}

}  // namespace
}  // namespace teleop::kinematics
