#pragma once
// The input policy of every arm solver (TiagoArmIk, SrsArmIk, G1ArmIk, DlsArmIk), so that
// they accept and reject the same targets: a target must be finite, with a rotation that is
// orthonormal to within rotation_tolerance<S>() in every entry of R^T R - I and right-handed
// (det R > 0); q_prev is made finite and brought inside the limits, so that even garbage in
// gives joints inside the limits out. docs/ik.md, "Input".

#include <array>
#include <cstddef>

#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::kinematics::detail {

/// Largest |R^T R - I| entry accepted as a rotation: 1e-3, or 1000 epsilon where that is
/// larger (Q16.16: 1000 LSB, 0.015). Loose enough for a rotation a float or fixed-point
/// pipeline has composed and rounded, tight enough to reject anything that is not one (a
/// scale of 1.001, a shear). Solvers that need an exact rotation re-orthonormalise it
/// (orthonormalised below); the others solve the target as given.
template <class S>
constexpr double rotation_tolerance() noexcept {
  return 1e3 * math::ScalarTraits<S>::kEpsilon > 1e-3 ? 1e3 * math::ScalarTraits<S>::kEpsilon
                                                      : 1e-3;
}

/// True when `target` is finite and its rotation orthonormal (rotation_tolerance) and
/// right-handed. With R^T R that near I, |det R| is near 1, so its sign alone tells a
/// rotation from a reflection.
template <class S>
bool valid_target(const math::Pose<S>& target) noexcept {
  for (int i = 0; i < 3; ++i) {
    if (!math::isfinite(target.translation(i))) {
      return false;
    }
    for (int j = 0; j < 3; ++j) {
      if (!math::isfinite(target.rotation(i, j))) {
        return false;
      }
    }
  }
  constexpr S tol = math::from_double<S>(rotation_tolerance<S>());  // folded: no run-time double
  const math::Mat3<S> g = target.rotation.transpose() * target.rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const S expect = i == j ? S(1) : S(0);
      if (math::abs(g(i, j) - expect) > tol) {
        return false;
      }
    }
  }
  return target.rotation.determinant() > S(0);
}

/// A valid target with its rotation re-orthonormalised (one Gram-Schmidt pass: x along the
/// first column, y the second made normal to x, z = x cross y), for a solver whose closed
/// form needs an exact rotation.
template <class S>
math::Pose<S> orthonormalised(const math::Pose<S>& target) noexcept {
  math::Pose<S> goal;
  const math::Vec3<S> x =
      target.rotation.col(0) / math::norm(math::Vec3<S>(target.rotation.col(0)));
  math::Vec3<S> y = target.rotation.col(1) - x * x.dot(target.rotation.col(1));
  y = y / math::norm(y);
  goal.rotation.col(0) = x;
  goal.rotation.col(1) = y;
  goal.rotation.col(2) = x.cross(y);
  goal.translation = target.translation;
  return goal;
}

/// q_prev made safe: a non-finite entry takes its joint's mid-range, then every joint is
/// clamped into the soft limits.
template <class S, std::size_t N>
std::array<S, N> sanitize_seed(const ChainKinematics<S, N>& chain,
                               const std::array<S, N>& q_prev) noexcept {
  std::array<S, N> q{};
  for (std::size_t i = 0; i < N; ++i) {
    const S mid = (chain.lower(i) + chain.upper(i)) / S(2);
    q[i] = math::isfinite(q_prev[i]) ? math::clamp(q_prev[i], chain.lower(i), chain.upper(i)) : mid;
  }
  return q;
}

/// The answer to an invalid target: the (safe) previous joints, flagged.
template <class S, std::size_t N>
IkResult<S, N> invalid_input_result(const std::array<S, N>& q_safe) noexcept {
  IkResult<S, N> r;
  r.q = q_safe;
  r.status = IkStatus::kInvalidInput;
  return r;
}

}  // namespace teleop::kinematics::detail
