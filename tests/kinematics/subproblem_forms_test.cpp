// The branch-free subproblem forms of firmware/kinematics/subproblems.hpp that the TIAGo
// closed form is written on (sp1_circle_angle, sp2_circle_points, sp3_form and
// sp3_form_angles, harmonic_form and harmonic_pair): their geometry, and the bits they
// share with the flagged subproblems.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>

#include "firmware/kinematics/subproblems.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/math/rotation.hpp"

namespace teleop::kinematics {
namespace {

using math::Q16_16;
using math::Vec3;

Vec3<double> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3<double>(n(rng), n(rng), n(rng)).normalized();
}

Vec3<double> rot(const Vec3<double>& k, double t, const Vec3<double>& p) {
  return math::axis_angle_to_matrix(k, t) * p;
}

template <class S>
Vec3<S> to(const Vec3<double>& v) {
  return Vec3<S>(math::from_double<S>(v(0)), math::from_double<S>(v(1)),
                 math::from_double<S>(v(2)));
}

TEST(Sp1CircleAngle, RecoversTheAngle_AndIsSp1sAngle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.7;
    const Vec3<double> q = rot(k, ang(rng), p);
    const double t = sp1_circle_angle(p, q, k, 0.0, 1e-12);
    EXPECT_LT((rot(k, t, p) - q).norm(), 1e-12);
    EXPECT_EQ(t, sp1_circle_point(p, q, k, 1e-9).theta[0]);  // the same bits
  }
}

TEST(Sp1CircleAngle, ReturnsTheFallback_WhenPLiesOnTheAxis) {
  const Vec3<double> k(0.0, 0.6, 0.8);
  EXPECT_EQ(sp1_circle_angle(Vec3<double>(k * 0.3), Vec3<double>(1, 0, 0), k, 0.25, 1e-9), 0.25);
  const Vec3<double> off = k * 0.3 + Vec3<double>(1e-12, 0, 0);
  EXPECT_EQ(sp1_circle_angle(off, Vec3<double>(1, 0, 0), k, 0.25, 1e-9), 0.25);
}

TEST(Sp1CircleAngle, CoordinateAxisFastPath_HasTheBitsOfTheGeneralForm_InFixedPoint) {
  std::mt19937 rng(12);
  for (int i = 0; i < 3000; ++i) {
    Vec3<Q16_16> k(Q16_16(0), Q16_16(0), Q16_16(0));
    k(i % 3) = (i / 3) % 2 == 0 ? Q16_16(1) : Q16_16(-1);
    const Vec3<Q16_16> p = to<Q16_16>(random_unit(rng) * 0.5);
    const Vec3<Q16_16> q = to<Q16_16>(random_unit(rng) * 0.5);
    const Q16_16 fast = sp1_circle_angle(p, q, k, Q16_16(0), math::from_double<Q16_16>(1e-3));
    const Q16_16 general = angle_about(normal_part(p, k), normal_part(q, k), k);
    EXPECT_EQ(fast.raw(), general.raw()) << i;
  }
}

TEST(Sp2CirclePoints, MeetOnBothCircles_AndGiveSp2sAngles) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  int met = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k1 = random_unit(rng);
    const Vec3<double> k2 = random_unit(rng);
    const Vec3<double> x = random_unit(rng) * 0.5;
    const Vec3<double> p1 = rot(k1, ang(rng), x);
    const Vec3<double> p2 = rot(k2, ang(rng), x);
    const ReachPoints<double> c = sp2_circle_points(p1, p2, k1, k2, k1.dot(k2), k1.cross(k2));
    ASSERT_GE(c.reach, -1e-12);
    for (const Vec3<double>& y : c.x) {
      EXPECT_NEAR(k1.dot(y), k1.dot(p1), 1e-9);
      EXPECT_NEAR(k2.dot(y), k2.dot(p2), 1e-9);
      EXPECT_NEAR(y.norm(), 0.5, 1e-9);
    }
    const AnglePairSolutions<double> s = sp2_two_circles(p1, p2, k1, k2, 1e-9);
    if (s.count == 2) {
      ++met;
      for (std::size_t j = 0; j < 2; ++j) {  // the same points, so the same bits
        EXPECT_EQ(s.theta1[j], sp1_circle_point(p1, c.x[j], k1, 1e-9).theta[0]);
        EXPECT_EQ(s.theta2[j], sp1_circle_point(p2, c.x[j], k2, 1e-9).theta[0]);
      }
    }
  }
  EXPECT_GT(met, 990);
}

TEST(Sp2CirclePoints, ReportNegativeReach_AndOnePoint_WhenTheCirclesMiss) {
  // Two circles about z and x of radius 1 at heights 0.9 on the unit sphere: they miss.
  const Vec3<double> k1(0, 0, 1);
  const Vec3<double> k2(1, 0, 0);
  const Vec3<double> p1(std::sqrt(1 - 0.81), 0, 0.9);
  const Vec3<double> p2(0.9, std::sqrt(1 - 0.81), 0);
  const ReachPoints<double> c = sp2_circle_points(p1, p2, k1, k2, k1.dot(k2), k1.cross(k2));
  EXPECT_LT(c.reach, 0.0);
  EXPECT_EQ(c.x[0], c.x[1]);
  EXPECT_TRUE(sp2_two_circles(p1, p2, k1, k2, 1e-9).least_squares);
}

TEST(Sp3Form, AnglesSolveTheCircleSphereEquation_ForEveryDistance) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.3;
    const Vec3<double> q = random_unit(rng) * 0.3;
    const CircleSphereForm<double> f = sp3_form(p, q, k);
    for (int j = 0; j < 10; ++j) {
      const double d = (rot(k, ang(rng), p) - q).norm();  // reachable
      const ReachAngles<double> a = sp3_form_angles(f, d * d);
      EXPECT_GE(a.reach, -1e-12);
      for (const double t : a.theta) {
        EXPECT_NEAR((rot(k, t, p) - q).norm(), d, 1e-9);
      }
      const AngleSolutions<double> s = sp3_circle_sphere(p, q, k, d, 1e-9);
      if (s.count == 2) {
        EXPECT_NEAR(s.theta[0], a.theta[0], 1e-6);
        EXPECT_NEAR(s.theta[1], a.theta[1], 1e-6);
      }
    }
    // Farther than the circle can reach: negative reach, both angles the nearest one.
    const double far =
        (p - k * k.dot(p)).norm() + (q - k * k.dot(q)).norm() + std::abs(k.dot(p) - k.dot(q)) + 0.1;
    const ReachAngles<double> a = sp3_form_angles(f, far * far);
    EXPECT_LT(a.reach, 0.0);
    EXPECT_LT((rot(k, a.theta[0], p) - rot(k, a.theta[1], p)).norm(), 1e-12);
  }
}

TEST(HarmonicForm, IsWhatSolveHarmonicSolves_BitForBit) {
  std::mt19937 rng(15);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = n(rng);
    const double b = n(rng);
    const double c = n(rng);
    const AngleSolutions<double> s = solve_harmonic(a, b, c, 1e-9);
    const HarmonicForm<double> f = harmonic_form(a, b);
    EXPECT_NEAR(f.rho * std::cos(0.3 - f.phi), a * std::cos(0.3) + b * std::sin(0.3), 1e-12);
    if (s.count == 2) {
      const std::array<double, 2> t = harmonic_pair(f.phi, c / f.rho);
      EXPECT_EQ(s.theta[0], t[0]);
      EXPECT_EQ(s.theta[1], t[1]);
    }
  }
}

}  // namespace
}  // namespace teleop::kinematics
