// The generic math instantiated with Q16.16, against the same templates in double:
// rotations, slerp and the rotation low-pass, the subproblems, chain FK on the TIAGo arm and
// DLS refinement. Tolerances are multiples of the Q16.16 LSB (1.53e-5), derived from the
// number of rounded operations on the path (comments give the count).

#include <gtest/gtest.h>

#include <random>

#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/subproblems.hpp"
#include "firmware/math/pose.hpp"
#include "firmware/math/rotation_filter.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/fixed_point/fixed_test_support.hpp"

namespace teleop::math::fixed_test {
namespace {

/// One draw per statement: the order in which a call's arguments are evaluated is
/// unspecified (GCC goes right to left on x86-64, left to right on aarch64), and every
/// target must see the same data.
Vec3<double> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double x = n(rng);
  const double y = n(rng);
  const double z = n(rng);
  return Vec3<double>(x, y, z).normalized();
}

Vec3<Q> to_q(const Vec3<double>& v) {
  return {Q(v.x()), Q(v.y()), Q(v.z())};
}

double max_lsb(const Mat3<Q>& got, const Mat3<double>& want) {
  double w = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w = std::max(w, lsb_error(got(i, j), want(i, j)));
  return w;
}

/// Angle difference wrapped to [-pi, pi], in LSB.
double angle_lsb(Q got, double want) {
  return std::fabs(std::remainder(static_cast<double>(got) - want, 2.0 * 3.141592653589793)) / kLsb;
}

TEST(FixedGeneric, ElementaryAndAxisAngleRotations_MatchDouble) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> a(-3.14, 3.14);
  for (int i = 0; i < scaled(5000); ++i) {
    const double r = a(rng), p = a(rng), y = a(rng);
    const double rq = static_cast<double>(Q(r)), pq = static_cast<double>(Q(p)),
                 yq = static_cast<double>(Q(y));
    // Entries are products of up to 3 rounded sines/cosines: ~0.5 LSB each, plus 2 products.
    ASSERT_LE(max_lsb(rpy_to_matrix(Q(r), Q(p), Q(y)), rpy_to_matrix(rq, pq, yq)), 3.0);
    const Vec3<double> k = random_unit(rng);
    const Vec3<Q> kq = to_q(k);
    const Vec3<double> kd(static_cast<double>(kq.x()), static_cast<double>(kq.y()),
                          static_cast<double>(kq.z()));
    ASSERT_LE(max_lsb(axis_angle_to_matrix(kq, Q(r)), axis_angle_to_matrix(kd, rq)), 4.0);
  }
}

TEST(FixedGeneric, QuaternionMatrixRoundTripAndAngles_MatchDouble) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> a(-3.1, 3.1);
  double worst_q = 0.0, worst_angle = 0.0, worst_log = 0.0;
  for (int i = 0; i < scaled(5000); ++i) {
    const Vec3<double> k = random_unit(rng);
    const double th = a(rng);
    const Mat3<double> rd = axis_angle_to_matrix(k, th);
    const Mat3<Q> r = axis_angle_to_matrix(to_q(k), Q(th));
    const auto qd = matrix_to_quat(rd);
    const auto q = matrix_to_quat(r);
    for (std::size_t c = 0; c < 4; ++c) worst_q = std::max(worst_q, lsb_error(q[c], qd[c]));
    const Vec3<double> ks = random_unit(rng);
    const Mat3<double> sd = axis_angle_to_matrix(ks, a(rng));
    Mat3<Q> s;
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n) s(m, n) = Q(sd(m, n));
    worst_angle = std::max(worst_angle,
                           angle_lsb(rotation_angle_between(r, s), rotation_angle_between(rd, sd)));
    const Vec3<Q> lg = rotation_log(r);
    const Vec3<double> lgd = rotation_log(rd);
    if (std::fabs(th) < 3.0) {  // near pi the log's sign flips between the two scalars
      for (int c = 0; c < 3; ++c) worst_log = std::max(worst_log, lsb_error(lg(c), lgd(c)));
    }
  }
  RecordProperty("quat_lsb", std::to_string(worst_q));
  RecordProperty("angle_lsb", std::to_string(worst_angle));
  RecordProperty("log_lsb", std::to_string(worst_log));
  // A quaternion component is a sqrt of a sum of matrix entries (each ~4 LSB) or a ratio
  // by one: measured 1.7 LSB.
  EXPECT_LE(worst_q, 8.0);
  // atan2 of |v| (math::norm: exact sum of raw squares) against the trace, each carrying a
  // few LSB of the product a^T b: measured 2.7 LSB; the log adds the axis division: 4.9.
  EXPECT_LE(worst_angle, 8.0);
  EXPECT_LE(worst_log, 16.0);
}

TEST(FixedGeneric, SlerpAndLowPass_MatchDouble) {
  std::mt19937 rng(43);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> t01(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < scaled(5000); ++i) {
    std::array<double, 4> a{n(rng), n(rng), n(rng), n(rng)}, b{n(rng), n(rng), n(rng), n(rng)};
    a = normalized(a);
    b = normalized(b);
    std::array<Q, 4> aq{}, bq{};
    for (std::size_t c = 0; c < 4; ++c) {
      aq[c] = Q(a[c]);
      bq[c] = Q(b[c]);
      a[c] = static_cast<double>(aq[c]);
      b[c] = static_cast<double>(bq[c]);
    }
    const double t = static_cast<double>(Q(t01(rng)));
    const auto sd = slerp(a, b, t);
    const auto sq = slerp(aq, bq, Q(t));
    for (std::size_t c = 0; c < 4; ++c) worst = std::max(worst, lsb_error(sq[c], sd[c]));
  }
  RecordProperty("slerp_lsb", std::to_string(worst));
  EXPECT_LE(worst, 16.0);  // measured 4.4: the sines' rounding over sin(theta)
  // The filter's fixed point: a constant target is reached and held.
  RotationLowPass<Q> lp(Q(low_pass_alpha(5.0, 0.002)));
  const std::array<Q, 4> target{Q(0.5), Q(0.5), Q(0.5), Q(0.5)};
  lp.reset({Q(1), Q(0), Q(0), Q(0)});
  for (int i = 0; i < 2000; ++i) lp.step(target);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_LE(lsb_error(lp.state()[c], 0.5), 64.0);
}

TEST(FixedGeneric, Subproblems_MatchDouble_OnWellConditionedData) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> a(-3.0, 3.0);
  const Q tol(1e-3);
  double w1 = 0.0, w2 = 0.0, w3 = 0.0;
  for (int i = 0; i < scaled(3000); ++i) {
    const Vec3<double> k = random_unit(rng);
    const Vec3<double> p = random_unit(rng) * 0.5;
    const double th = a(rng);
    const Vec3<double> q = axis_angle_to_matrix(k, th) * p;
    if ((p - k * k.dot(p)).norm() < 0.2) continue;  // keep the circle well defined
    const auto s1 = kinematics::sp1_circle_point(to_q(p), to_q(q), to_q(k), tol);
    w1 = std::max(w1, angle_lsb(s1.theta[0], th));
    // sp3: the distance from rot(k, th) p to a point is d; th must be one of two answers.
    const Vec3<double> c = random_unit(rng) * 0.4;
    // sp3 solves A cos + B sin = C with rho = sqrt(A^2 + B^2) = |c_perp| |p_perp| (the parts
    // off the axis). Q16.16 rounds A^2 + B^2 to the LSB, so rho >= 0.1 (A^2 + B^2 >= 655 LSB)
    // keeps the ratio C / rho within ~50 LSB; a smaller rho is ill-conditioned in the format.
    const bool rho_large = (c - k * k.dot(c)).norm() * (p - k * k.dot(p)).norm() >= 0.1;
    const double d = (q - c).norm();
    const auto s3d = kinematics::sp3_circle_sphere(p, c, k, d, 1e-9);
    const auto s3 = kinematics::sp3_circle_sphere(to_q(p), to_q(c), to_q(k), Q(d), tol);
    if (s3d.count == 2 && s3.count == 2) {
      const double e =
          std::min(angle_lsb(s3.theta[0], s3d.theta[0]) + angle_lsb(s3.theta[1], s3d.theta[1]),
                   angle_lsb(s3.theta[0], s3d.theta[1]) + angle_lsb(s3.theta[1], s3d.theta[0]));
      // Skip near-tangent cases (acos of a ratio near 1, an unbounded derivative).
      const double gap = std::fabs(std::remainder(s3d.theta[0] - s3d.theta[1], 6.283185307));
      if (gap > 0.2 && rho_large) w3 = std::max(w3, e / 2.0);
    }
    // sp2: two circles meeting at x = rot(k1, t1) p1 = rot(k2, t2) p2.
    const Vec3<double> k1 = random_unit(rng), k2 = random_unit(rng);
    if (std::fabs(k1.dot(k2)) > 0.9) continue;
    const Vec3<double> x = random_unit(rng) * 0.5;
    // Each circle must have a radius (x off both axes), else sp1 inside is ill-conditioned.
    const bool circles = (x - k1 * k1.dot(x)).norm() > 0.15 && (x - k2 * k2.dot(x)).norm() > 0.15;
    const Vec3<double> p1 = axis_angle_to_matrix(k1, -0.7) * x;
    const Vec3<double> p2 = axis_angle_to_matrix(k2, 1.1) * x;
    const auto s2d = kinematics::sp2_two_circles(p1, p2, k1, k2, 1e-9);
    const auto s2 = kinematics::sp2_two_circles(to_q(p1), to_q(p2), to_q(k1), to_q(k2), tol);
    const double gap2 = std::fabs(std::remainder(s2d.theta1[0] - s2d.theta1[1], 6.283185307));
    if (s2d.count == 2 && s2.count == 2 && gap2 > 0.2 &&
        circles) {  // else gamma ~ 0: ill-conditioned
      for (std::size_t j = 0; j < 2; ++j) {
        w2 = std::max(w2, std::min(angle_lsb(s2.theta1[j], s2d.theta1[j]),
                                   angle_lsb(s2.theta1[j], s2d.theta1[1 - j])));
      }
    }
  }
  RecordProperty("sp1_lsb", std::to_string(w1));
  RecordProperty("sp2_lsb", std::to_string(w2));
  RecordProperty("sp3_lsb", std::to_string(w3));
  // atan2 of two dot products with ~2 LSB of noise, over |pp|^2 >= 0.04: <= 50 LSB.
  EXPECT_LE(w1, 64.0);
  // gamma = sqrt of a difference, then sp1: conditioning, not the format (measured ~480).
  EXPECT_LE(w2, 1024.0);
  EXPECT_LE(w3, 1024.0);  // acos(C / rho): 1/sin(delta) <= 10 times ~50 LSB on the ratio
}

TEST(FixedGeneric, TiagoChainFk_MatchesDouble_OverTheJointSpace) {
  using kinematics::ChainKinematics;
  const auto& spec = robots::kTiagoSpec.arms[0];
  const ChainKinematics<double, 7> fd(spec);
  const ChainKinematics<Q, 7> fq(spec);
  std::mt19937 rng(45);
  double worst_p = 0.0, worst_r = 0.0;
  for (int i = 0; i < scaled(5000); ++i) {
    std::array<double, 7> qd{};
    std::array<Q, 7> qq{};
    for (std::size_t j = 0; j < 7; ++j) {
      std::uniform_real_distribution<double> u(spec.joints[j].soft_lower_rad(),
                                               spec.joints[j].soft_upper_rad());
      qq[j] = Q(u(rng));
      qd[j] = static_cast<double>(qq[j]);
    }
    const Pose<double> xd = fd.fk(qd);
    const Pose<Q> xq = fq.fk(qq);
    for (int c = 0; c < 3; ++c)
      worst_p = std::max(worst_p, lsb_error(xq.translation(c), xd.translation(c)));
    worst_r = std::max(worst_r, max_lsb(xq.rotation, xd.rotation));
  }
  RecordProperty("fk_position_lsb", std::to_string(worst_p));
  RecordProperty("fk_rotation_lsb", std::to_string(worst_r));
  // 15 rounded 3x3 products (origin, joint), each entry ~1.5 LSB, errors partly cancelling:
  // measured 4.3 LSB (66 um) in position and 4.1 LSB in rotation entries.
  EXPECT_LE(worst_p, 16.0);
  EXPECT_LE(worst_r, 16.0);
}

TEST(FixedGeneric, DlsRefine_ConvergesInQ16_ToFormatTolerance) {
  using kinematics::ChainKinematics;
  const auto& spec = robots::kTiagoSpec.arms[0];
  const ChainKinematics<Q, 7> fq(spec);
  const ChainKinematics<double, 7> fd(spec);
  std::mt19937 rng(46);
  int solved = 0;
  int solved_double = 0;
  const int n = scaled(100);
  for (int i = 0; i < n; ++i) {
    std::array<Q, 7> goal{}, seed{};
    for (std::size_t j = 0; j < 7; ++j) {
      const double lo = spec.joints[j].soft_lower_rad(), hi = spec.joints[j].soft_upper_rad();
      std::uniform_real_distribution<double> u(lo + 0.2, hi - 0.2);
      const double g = u(rng);
      goal[j] = Q(g);
      seed[j] = Q(std::clamp(g + 0.1 * (static_cast<double>(rng() % 3) - 1.0), lo, hi));
    }
    const Pose<Q> target = fq.fk(goal);
    const kinematics::DlsConfig<Q> cfg{20, Q(0.05), Q(0.2), Q(0.3)};
    // Tolerances from the format: 128 LSB = 2 mm, 256 LSB = 3.9 mrad (FK carries ~5 LSB).
    const kinematics::IkTolerance<Q> tol{Q(128 * kLsb), Q(256 * kLsb)};
    const auto r = kinematics::dls_refine(fq, target, seed, cfg, tol);
    EXPECT_TRUE(fq.within_limits(r.q));
    solved += r.status == kinematics::IkStatus::kSolved ? 1 : 0;
    std::array<double, 7> seed_d{};
    for (std::size_t j = 0; j < 7; ++j) seed_d[j] = static_cast<double>(seed[j]);
    const auto rd =
        kinematics::dls_refine(fd, fd.fk([&] {
          std::array<double, 7> g{};
          for (std::size_t j = 0; j < 7; ++j) g[j] = static_cast<double>(goal[j]);
          return g;
        }()),
                               seed_d, kinematics::DlsConfig<double>{20, 0.05, 0.2, 0.3},
                               kinematics::IkTolerance<double>{128 * kLsb, 256 * kLsb});
    solved_double += rd.status == kinematics::IkStatus::kSolved ? 1 : 0;
  }
  RecordProperty("solved_q16", solved);
  RecordProperty("solved_double", solved_double);
  // Q16.16 solves what double solves, give or take the format's noise on the stopping test.
  EXPECT_GE(solved, solved_double - n / 20);
}

}  // namespace
}  // namespace teleop::math::fixed_test
