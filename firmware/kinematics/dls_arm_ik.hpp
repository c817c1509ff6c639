#pragma once
// A generic 7-DoF arm solver over dls_refine, with the same API as the analytic solvers
// (TiagoArmIk, SrsArmIk, G1ArmIk): seeded by the previous joints, a fixed iteration bound,
// joints always inside the soft limits. It is the stand-in a profile binds to until its
// analytic solver exists, and the reference the control tests can run against any arm.

#include <array>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/detail/ik_input.hpp"
#include "firmware/kinematics/dls_refine.hpp"

namespace teleop::kinematics {

template <class S>
class DlsArmIk {
 public:
  static constexpr std::size_t kN = kArmJoints;
  using Joints = std::array<S, kN>;

  /// Converts the spec once; solve() then does bounded work.
  explicit DlsArmIk(const ArmSpec& spec) noexcept : chain_(spec) {}

  /// Joints reaching `target_in_torso_link` (tool pose), seeded at q_prev made finite and
  /// clamped into the limits. An invalid target (detail/ik_input.hpp: non-finite, or not a
  /// rotation) returns that seed with kInvalidInput.
  IkResult<S, kN> solve(const math::Pose<S>& target_in_torso_link,
                        const std::array<S, kN>& q_prev) const noexcept {
    const std::array<S, kN> q0 = detail::sanitize_seed(chain_, q_prev);
    if (!detail::valid_target(target_in_torso_link)) {
      return detail::invalid_input_result(q0);
    }
    const DlsConfig<S> cfg{kIterations, math::from_double<S>(0.02), math::from_double<S>(0.2),
                           math::from_double<S>(0.2)};
    const IkTolerance<S> tol{math::from_double<S>(1e-4), math::from_double<S>(1e-3)};
    return dls_refine(chain_, target_in_torso_link, q0, cfg, tol);
  }

  const ChainKinematics<S, kN>& chain() const noexcept { return chain_; }

  /// Iteration bound: at 500 Hz the target moves a few mm per tick, so a warm start needs
  /// one or two iterations; the bound caps the work on a jump.
  static constexpr int kIterations = 8;

 private:
  ChainKinematics<S, kN> chain_;
};

}  // namespace teleop::kinematics
