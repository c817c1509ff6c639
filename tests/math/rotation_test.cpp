#include <gtest/gtest.h>

#include <random>

#include "firmware/math/pose.hpp"
#include "firmware/math/rotation_filter.hpp"

namespace teleop::math {
namespace {

template <class S>
class RotationTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RotationTyped, Scalars);

template <class S>
S tol() {
  return std::is_same_v<S, float> ? S(2e-5) : S(1e-12);
}

TYPED_TEST(RotationTyped, QuatMatrixRoundTrip_OverRandomRotations) {
  using S = TypeParam;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    std::array<double, 4> qd{n(rng), n(rng), n(rng), n(rng)};
    const double len = std::sqrt(qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2] + qd[3] * qd[3]);
    std::array<S, 4> q{};
    for (std::size_t k = 0; k < 4; ++k) q[k] = static_cast<S>(qd[k] / len);
    if (q[0] < S(0))
      for (S& c : q) c = -c;
    const Mat3<S> r = quat_to_matrix(q[0], q[1], q[2], q[3]);
    const auto back = matrix_to_quat(r);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(back[k], q[k], 10 * tol<S>());
    EXPECT_NEAR(rotation_angle_between(r, quat_to_matrix(back[0], back[1], back[2], back[3])), S(0),
                20 * tol<S>());
  }
}

TYPED_TEST(RotationTyped, RpyMatchesUrdfOrder) {
  using S = TypeParam;
  const Mat3<S> r = rpy_to_matrix(S(0.3), S(-0.2), S(1.1));
  const Mat3<S> expected = rot_z(S(1.1)) * rot_y(S(-0.2)) * rot_x(S(0.3));
  EXPECT_LT((r - expected).norm(), tol<S>());
  // Rz(90 deg) maps x to y.
  const Vec3<S> y = rpy_to_matrix(S(0), S(0), pi<S>() / S(2)) * Vec3<S>(S(1), S(0), S(0));
  EXPECT_NEAR(y.y(), S(1), tol<S>());
}

TYPED_TEST(RotationTyped, RotationLogInvertsRodrigues_IncludingNearPi) {
  using S = TypeParam;
  const Vec3<S> axis = Vec3<S>(S(1), S(2), S(-0.5)).normalized();
  for (double a : {1e-9, 0.3, 2.0, 3.1, 3.14159}) {
    const Mat3<S> r = axis_angle_to_matrix(axis, static_cast<S>(a));
    const Vec3<S> v = rotation_log(r);
    const Mat3<S> back = axis_angle_to_matrix(Vec3<S>(v.normalized()), norm(v));
    EXPECT_LT(rotation_angle_between(r, back), S(100) * tol<S>()) << a;
  }
}

TYPED_TEST(RotationTyped, WrapAngle_MapsIntoHalfOpenInterval) {
  using S = TypeParam;
  EXPECT_NEAR(wrap_angle(S(3.5)), S(3.5) - S(2) * pi<S>(), S(10) * tol<S>());
  EXPECT_NEAR(wrap_angle(S(-7.0)), S(-7.0) + S(2) * pi<S>(), S(10) * tol<S>());
  EXPECT_NEAR(wrap_angle(pi<S>()), -pi<S>(), S(10) * tol<S>());
  EXPECT_NEAR(wrap_angle(S(0.25)), S(0.25), tol<S>());
}

TYPED_TEST(RotationTyped, Slerp_HalfwayIsHalfTheAngle) {
  using S = TypeParam;
  const std::array<S, 4> a{S(1), S(0), S(0), S(0)};
  const S half = S(0.5);  // rotation by 1 rad about z
  const std::array<S, 4> b{cos(half), S(0), S(0), sin(half)};
  const auto m = slerp(a, b, S(0.5));
  EXPECT_NEAR(m[0], cos(S(0.25)), tol<S>() * S(10));
  EXPECT_NEAR(m[3], sin(S(0.25)), tol<S>() * S(10));
  // Takes the short way when b is given with the opposite sign.
  const std::array<S, 4> nb{-b[0], -b[1], -b[2], -b[3]};
  const auto m2 = slerp(a, nb, S(0.5));
  EXPECT_NEAR(std::abs(m2[0]), cos(S(0.25)), tol<S>() * S(10));
}

TEST(RotationLowPass, StepResponseFollowsFirstOrderLaw) {
  const double alpha = low_pass_alpha(2.0, 0.002);
  EXPECT_NEAR(alpha, 1.0 - std::exp(-2.0 * M_PI * 2.0 * 0.002), 1e-15);
  RotationLowPass<double> f(alpha);
  f.reset({1, 0, 0, 0});
  const double target_angle = 1.0;
  const std::array<double, 4> target{std::cos(target_angle / 2), 0, 0, std::sin(target_angle / 2)};
  for (int k = 1; k <= 50; ++k) {
    const auto& s = f.step(target);
    const double angle = 2.0 * std::atan2(s[3], s[0]);
    EXPECT_NEAR(angle, target_angle * (1.0 - std::pow(1.0 - alpha, k)), 1e-9) << k;
  }
}

TEST(Pose, InverseComposesToIdentity) {
  Pose<double> p{rpy_to_matrix(0.1, 0.2, 0.3), Vec3<double>(1, -2, 0.5)};
  const Pose<double> i = p * p.inverse();
  EXPECT_LT((i.rotation - Mat3<double>::Identity()).norm(), 1e-15);
  EXPECT_LT(i.translation.norm(), 1e-15);
}

}  // namespace
}  // namespace teleop::math
