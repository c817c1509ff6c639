#pragma once
// Helpers shared by the kinematics tests: deterministic random in-limit joints, the test
// scale (TELEOP_TEST_SCALE, 0.1 under ASan), pose errors in double.

#include <array>
#include <cstddef>
#include <random>

#include "firmware/kinematics/chain.hpp"
#include "firmware/math/rotation.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::kinematics::testing {

/// Number of samples for a randomized loop of nominal size n, scaled by TELEOP_TEST_SCALE.
using test_support::scaled;

/// Uniform joints inside the chain's soft limits, drawn in double and converted to S (the
/// same draws for every scalar).
template <class S, std::size_t N>
std::array<S, N> random_joints(const ChainKinematics<S, N>& c, std::mt19937_64& rng) {
  std::array<S, N> q{};
  for (std::size_t i = 0; i < N; ++i) {
    std::uniform_real_distribution<double> u(math::to_double(c.lower(i)),
                                             math::to_double(c.upper(i)));
    q[i] = math::from_double<S>(u(rng));
  }
  return q;
}

/// Mid-range joints (the cold seed).
template <class S, std::size_t N>
std::array<S, N> mid_range(const ChainKinematics<S, N>& c) {
  std::array<S, N> q{};
  for (std::size_t i = 0; i < N; ++i) {
    q[i] = (c.lower(i) + c.upper(i)) / S(2);
  }
  return q;
}

template <class To, class From, std::size_t N>
std::array<To, N> cast_joints(const std::array<From, N>& q) {
  std::array<To, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = static_cast<To>(q[i]);
  }
  return out;
}

template <class To, class From>
math::Pose<To> cast_pose(const math::Pose<From>& p) {
  return math::Pose<To>{p.rotation.template cast<To>(), p.translation.template cast<To>()};
}

struct PoseError {
  double position_m;
  double orientation_rad;
};

/// Error of a pose against another, evaluated in double.
template <class S>
PoseError pose_error_double(const math::Pose<S>& a, const math::Pose<S>& b) {
  const math::Pose<double> ad = cast_pose<double>(a);
  const math::Pose<double> bd = cast_pose<double>(b);
  return {(ad.translation - bd.translation).norm(),
          math::rotation_angle_between(ad.rotation, bd.rotation)};
}

/// Largest |a_i - b_i|.
template <class S, std::size_t N>
double max_abs_diff(const std::array<S, N>& a, const std::array<S, N>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    m = d < 0 ? (-d > m ? -d : m) : (d > m ? d : m);
  }
  return m;
}

}  // namespace teleop::kinematics::testing
