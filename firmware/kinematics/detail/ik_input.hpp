#pragma once
// Input checks every arm solver shares: a target must be finite with an orthonormal,
// right-handed rotation; q_prev is made finite and brought inside the limits so that even
// garbage in gives joints inside the limits out.

#include <array>
#include <cstddef>

#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::kinematics::detail {

/// Largest |R^T R - I| entry (and |det R - 1|) accepted as a rotation: 1e-6 in double,
/// about 1e-4 in float (1000 epsilon).
template <class S>
constexpr double rotation_tolerance() noexcept {
  return 1e3 * math::ScalarTraits<S>::kEpsilon > 1e-6 ? 1e3 * math::ScalarTraits<S>::kEpsilon
                                                      : 1e-6;
}

/// True when `target` is finite and its rotation orthonormal and right-handed.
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
  const S tol = math::from_double<S>(rotation_tolerance<S>());
  const math::Mat3<S> g = target.rotation.transpose() * target.rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const S expect = i == j ? S(1) : S(0);
      if (math::abs(g(i, j) - expect) > tol) {
        return false;
      }
    }
  }
  return math::abs(target.rotation.determinant() - S(1)) <= tol;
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
