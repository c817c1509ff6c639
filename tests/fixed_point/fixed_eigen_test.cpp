// Eigen fixed-size matrices over Q16.16 against the same computation in double: the
// operations the core uses (products, transpose, dot, cross, squaredNorm, norm, block,
// Identity/Zero, Quaternion, cholesky_solve).

#include <gtest/gtest.h>

#include <random>

#include "firmware/math/linalg.hpp"
#include "tests/fixed_point/fixed_test_support.hpp"

namespace teleop::math::fixed_test {
namespace {

template <int R, int C>
Mat<Q, R, C> to_q(const Mat<double, R, C>& m) {
  Mat<Q, R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out(i, j) = Q(m(i, j));
  return out;
}

template <int R, int C>
double max_lsb(const Mat<Q, R, C>& got, const Mat<double, R, C>& want) {
  double w = 0.0;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) w = std::max(w, lsb_error(got(i, j), want(i, j)));
  return w;
}

template <int R, int C>
Mat<double, R, C> random_matrix(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Mat<double, R, C> m;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = static_cast<double>(Q(u(rng)));  // exact in both
  return m;
}

TEST(FixedEigen, IdentityZeroAndBlock) {
  const Mat3<Q> i = Mat3<Q>::Identity();
  EXPECT_EQ(i(0, 0), Q(1));
  EXPECT_EQ(i(0, 1), Q(0));
  EXPECT_EQ(Vec3<Q>::Zero().squaredNorm(), Q(0));
  Mat<Q, 6, 7> j = Mat<Q, 6, 7>::Zero();
  j.block<3, 1>(3, 2) = Vec3<Q>(Q(1), Q(2), Q(3));
  EXPECT_EQ(j(4, 2), Q(2));
  EXPECT_EQ(j.col(2).tail<3>().sum(), Q(6));
}

TEST(FixedEigen, ProductsTransposeDotCross_MatchDouble) {
  std::mt19937 rng(31);
  for (int it = 0; it < scaled(5000); ++it) {
    const Mat3<double> a = random_matrix<3, 3>(rng, 2.0);
    const Mat3<double> b = random_matrix<3, 3>(rng, 2.0);
    const Vec3<double> u = random_matrix<3, 1>(rng, 3.0);
    const Vec3<double> v = random_matrix<3, 1>(rng, 3.0);
    // Each entry: 3 rounded products (0.5 LSB each), exact sums.
    ASSERT_LE((max_lsb<3, 3>(to_q<3, 3>(a) * to_q<3, 3>(b), a * b)), 1.5);
    ASSERT_LE((max_lsb<3, 3>(to_q<3, 3>(a).transpose() * to_q<3, 3>(b), a.transpose() * b)), 1.5);
    ASSERT_LE((max_lsb<3, 1>(to_q<3, 3>(a) * to_q<3, 1>(u), a * u)), 1.5);
    ASSERT_LE(lsb_error(to_q<3, 1>(u).dot(to_q<3, 1>(v)), u.dot(v)), 1.5);
    ASSERT_LE((max_lsb<3, 1>(to_q<3, 1>(u).cross(to_q<3, 1>(v)), u.cross(v))), 1.0);
    ASSERT_LE(lsb_error(to_q<3, 1>(u).squaredNorm(), u.squaredNorm()), 1.5);
    // norm: the sqrt of a value off by <= 1.5 LSB, then rounded.
    ASSERT_LE(lsb_error(to_q<3, 1>(u).norm(), u.norm()), 0.5 + 1.5 / (2.0 * u.norm()) + 0.01);
    ASSERT_LE(lsb_error(norm(to_q<3, 1>(u)), u.norm()), 0.5 + 1.5 / (2.0 * u.norm()) + 0.01);
  }
}

TEST(FixedEigen, ProductsDoNotDependOnSummationOrder) {
  // In range, fixed-point sums are exact, so any evaluation order gives the same bits.
  std::mt19937 rng(32);
  for (int it = 0; it < scaled(2000); ++it) {
    const Mat<Q, 6, 7> j = to_q<6, 7>(random_matrix<6, 7>(rng, 1.0));
    const Mat<Q, 6, 6> a = j * j.transpose();
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        Q backwards(0);
        for (int k = 6; k >= 0; --k) backwards += j(r, k) * j(c, k);
        ASSERT_EQ(a(r, c), backwards);
      }
    }
  }
}

TEST(FixedEigen, QuaternionRoundTrip_MatchesDouble) {
  std::mt19937 rng(33);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int it = 0; it < scaled(3000); ++it) {
    const double w = n(rng), x = n(rng), y = n(rng), z = n(rng);  // in order on every target
    Eigen::Quaterniond qd(w, x, y, z);
    qd.normalize();
    const Eigen::Quaternion<Q> q(Q(qd.w()), Q(qd.x()), Q(qd.y()), Q(qd.z()));
    const Mat3<Q> r = q.normalized().toRotationMatrix();
    ASSERT_LE((max_lsb<3, 3>(r, qd.toRotationMatrix())), 8.0);
    const Eigen::Quaternion<Q> back(r);
    const double sign = back.w() < Q(0) ? -1.0 : 1.0;
    const double dsign = qd.w() < 0.0 ? -1.0 : 1.0;
    ASSERT_LE(lsb_error(back.w(), sign * dsign * qd.w()), 32.0);
    ASSERT_LE(lsb_error((q * q.conjugate()).w(), 1.0), 4.0);
  }
}

TEST(FixedEigen, CholeskySolve_MatchesDouble) {
  std::mt19937 rng(34);
  for (int it = 0; it < scaled(2000); ++it) {
    const Mat<double, 6, 7> jd = random_matrix<6, 7>(rng, 1.0);
    Mat<double, 6, 6> ad = jd * jd.transpose();
    ad += 0.01 * Mat<double, 6, 6>::Identity();  // the DLS damping, lambda = 0.1
    const Vec<double, 6> bd = random_matrix<6, 1>(rng, 0.1);
    const Mat<Q, 6, 6> a = to_q<6, 6>(ad);
    Vec<double, 6> xd;
    Vec<Q, 6> x;
    ASSERT_TRUE((cholesky_solve<double, 6>(ad, bd, xd)));
    ASSERT_TRUE((cholesky_solve<Q, 6>(a, to_q<6, 1>(bd), x)));
    // Inputs are rounded, so the yardstick is the conditioning: |dx| <~ cond(A) |db| with
    // |db| ~ 1 LSB; we check the residual instead, which does not depend on cond(A).
    Vec<double, 6> xq;
    for (int i = 0; i < 6; ++i) xq(i) = static_cast<double>(x(i));
    const double residual = (ad * xq - bd).cwiseAbs().maxCoeff() / kLsb;
    EXPECT_LE(residual, 64.0) << "iteration " << it;
  }
}

}  // namespace
}  // namespace teleop::math::fixed_test
