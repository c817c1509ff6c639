#include "firmware/kinematics/subproblems.hpp"

#include <gtest/gtest.h>

#include <random>

#include "firmware/math/rotation.hpp"

namespace teleop::kinematics {
namespace {

using math::Vec3;

Vec3<double> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3<double>(n(rng), n(rng), n(rng)).normalized();
}

Vec3<double> rot(const Vec3<double>& k, double t, const Vec3<double>& p) {
  return math::axis_angle_to_matrix(k, t) * p;
}

TEST(Subproblem1, RecoversTheAngle_OnRandomData) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.7;
    const double t = ang(rng);
    const auto s = sp1_circle_point(p, rot(k, t, p), k, 1e-9);
    ASSERT_EQ(s.count, 1);
    EXPECT_FALSE(s.least_squares);
    EXPECT_LT((rot(k, s.theta[0], p) - rot(k, t, p)).norm(), 1e-12);
  }
}

TEST(Subproblem1, FlagsLeastSquares_WhenRadiiDiffer) {
  const Vec3<double> k(0, 0, 1);
  const auto s = sp1_circle_point(Vec3<double>(1, 0, 0), Vec3<double>(0, 2, 0), k, 1e-9);
  EXPECT_TRUE(s.least_squares);
  EXPECT_NEAR(s.theta[0], M_PI / 2, 1e-12);  // still aligns the projections
}

TEST(Subproblem2, BothSolutionsSatisfyTheEquation) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k1 = random_unit(rng);
    const Vec3<double> k2 = random_unit(rng);
    const Vec3<double> x = random_unit(rng);
    const Vec3<double> p1 = rot(k1, -ang(rng), x);
    const Vec3<double> p2 = rot(k2, -ang(rng), x);
    const auto s = sp2_two_circles(p1, p2, k1, k2, 1e-9);
    EXPECT_FALSE(s.least_squares);
    ASSERT_GE(s.count, 1);
    for (int j = 0; j < s.count; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      EXPECT_LT((rot(k1, s.theta1[uj], p1) - rot(k2, s.theta2[uj], p2)).norm(), 1e-9);
    }
  }
}

TEST(Subproblem3, BothSolutionsHaveTheDistance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.5;
    const Vec3<double> q = random_unit(rng) * 0.3;
    const double d = (rot(k, ang(rng), p) - q).norm();
    const auto s = sp3_circle_sphere(p, q, k, d, 1e-9);
    EXPECT_FALSE(s.least_squares);
    for (int j = 0; j < s.count; ++j) {
      EXPECT_NEAR((rot(k, s.theta[static_cast<std::size_t>(j)], p) - q).norm(), d, 1e-9);
    }
  }
}

TEST(Subproblem3, OutOfReach_GivesNearestAndFlags) {
  const Vec3<double> k(0, 0, 1);
  const Vec3<double> p(1, 0, 0);
  const Vec3<double> q(0, 0, 0);
  const auto s = sp3_circle_sphere(Vec3<double>(1, 0, 0), Vec3<double>(3, 0, 0), k, 0.5, 1e-9);
  EXPECT_TRUE(s.least_squares);
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(s.theta[0], 0.0, 1e-12);  // closest point of the circle to q
  (void)p;
  (void)q;
}

TEST(Subproblem4, SolutionsLieOnThePlane) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> h = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.4;
    const double d = h.dot(rot(k, ang(rng), p));
    const auto s = sp4_circle_plane(h, p, k, d, 1e-9);
    for (int j = 0; j < s.count; ++j) {
      EXPECT_NEAR(h.dot(rot(k, s.theta[static_cast<std::size_t>(j)], p)), d, 1e-9);
    }
  }
}

}  // namespace
}  // namespace teleop::kinematics
