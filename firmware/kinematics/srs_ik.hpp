#pragma once
// Closed-form IK of an exact S-R-S arm (iiwa-like: axes 1-3 and 5-7 meet in a point) in the
// arm angle psi, after Shimizu et al. 2008, on the subproblem kernel. The joint-limit-
// feasible psi intervals are found analytically; psi is the feasible value nearest the
// previous arm angle, and of the (up to) 8 branches the one nearest q_prev is returned.
// Derivation and bounds: docs/ik.md.

#include <array>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/detail/ik_input.hpp"
#include "firmware/kinematics/detail/srs_core.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::kinematics {

template <class S>
class SrsArmIk {
 public:
  using Joints = std::array<S, 7>;

  /// Converts the spec once (chain data, S-R-S geometry, limit tables).
  explicit SrsArmIk(const ArmSpec& spec) noexcept
      : chain_(spec),
        core_(detail::srs_geometry_from_chain(chain_, false), lowers(chain_), uppers(chain_)) {}

  /// target: grasping-point pose in the chain base (torso link) frame. q_prev: previous
  /// joints (warm) or a mid-range seed (cold) [rad]. Bounded work; q always inside the soft
  /// limits. Statuses: kSolved (within tolerance()); kOutOfReach / kOrientationUnreachable
  /// (the least-violating branch, clamped, then a fixed DLS polish toward the target);
  /// kInvalidInput (q = q_prev made finite and clamped).
  IkResult<S, 7> solve(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    const Joints q0 = detail::sanitize_seed(chain_, q_prev);
    if (!detail::valid_target(target)) {
      return detail::invalid_input_result(q0);
    }
    const detail::SrsSetup<S> setup = core_.setup(target, q0);
    detail::SrsCandidate<S> c = core_.previous_branch_at_previous_psi(setup, q0);
    if (!c.feasible || max_step(c.q, q0) > math::from_double<S>(kFastPathRad)) {
      const detail::SrsCandidate<S> full = core_.best_in_intervals(setup, q0);
      if (full.feasible && (!c.feasible || full.cost < c.cost)) {
        c = full;
      }
    }
    if (c.feasible) {
      IkResult<S, 7> r;
      r.q = c.q;
      pose_error(chain_, r.q, target, r.position_error_m, r.orientation_error_rad);
      r.status = classify(r.position_error_m, r.orientation_error_rad, tolerance());
      // Near a singular wrist or a stretched elbow the closed form loses a few digits (an
      // answer within kPolishRadiusM but not within tolerance(), or in float farther than
      // kFloatPolishM from exact): a few Newton-like steps restore what they can. Such an
      // answer, its position reached, is the nearest pose there is (it differs from the
      // target by rounding alone): it is returned without the fallback below.
      const bool rough = r.status != IkStatus::kSolved ||
                         (!is_double() && weighted(r) > math::from_double<S>(kFloatPolishM));
      if (!rough) {
        return r;
      }
      if (weighted(r) < math::from_double<S>(kPolishRadiusM)) {
        const DlsConfig<S> cfg{kNearIterations, math::from_double<S>(1e-6),
                               math::from_double<S>(kOrientationScaleM), math::from_double<S>(0.2)};
        const double t = is_double() ? 1e-13 : 2e-6;
        const IkTolerance<S> converge{math::from_double<S>(t), math::from_double<S>(t)};
        const IkResult<S, 7> p =
            dls_refine_adaptive(chain_, target, r.q, cfg, S(1), converge, tolerance());
        if (better(p, r)) {
          r = p;
        }
        if (r.status != IkStatus::kOutOfReach) {
          return r;
        }
      }
      if (r.status == IkStatus::kSolved) {
        return r;
      }
    }
    // No branch reaches the pose inside the limits: the least-violating branch, clamped.
    // Out of reach, that is the arm stretched toward the target's wrist centre with the
    // orientation kept. Where limits are the cause, a fixed number of damped steps may find
    // a nearer pose; it is kept only if its weighted error is smaller.
    const detail::SrsCandidate<S> lv = core_.least_violating(setup, q0);
    IkResult<S, 7> r;
    r.q = lv.q;
    pose_error(chain_, r.q, target, r.position_error_m, r.orientation_error_rad);
    r.status = classify(r.position_error_m, r.orientation_error_rad, tolerance());
    if (lv.position_exact) {
      const DlsConfig<S> cfg{kPolishIterations, math::from_double<S>(0.01),
                             math::from_double<S>(kOrientationScaleM), math::from_double<S>(0.2)};
      const IkResult<S, 7> p =
          dls_refine_adaptive(chain_, target, lv.q, cfg, S(0), tolerance(), tolerance());
      if (weighted(p) < weighted(r)) {
        r = p;
      }
    }
    if (r.status == IkStatus::kSolved) {
      return r;
    }
    // kOutOfReach is a claim about the position: reach for the position alone first, and
    // answer kOrientationUnreachable when it is reached.
    const IkResult<S, 7> p = position_refine(
        chain_, target, r.q, kReachIterations, math::from_double<S>(1e-6),
        math::from_double<S>(0.3),
        math::from_double<S>(math::ScalarTraits<S>::kEpsilon < 1e-10 ? 1e-13 : 2e-6), tolerance());
    return p.status == IkStatus::kOrientationUnreachable ? p : r;
  }

  const ChainKinematics<S, 7>& chain() const noexcept { return chain_; }

  /// Tolerances of kSolved: 1e-9 m / 1e-9 rad in double, 1e-4 in float.
  static IkTolerance<S> tolerance() noexcept {
    const double t = math::ScalarTraits<S>::kEpsilon < 1e-10 ? 1e-9 : 1e-4;
    return {math::from_double<S>(t), math::from_double<S>(t)};
  }

  /// A candidate at the previous arm angle further than this [rad] in any joint from q_prev
  /// is not taken without looking at every branch's feasible intervals.
  static constexpr double kFastPathRad = 0.35;
  /// Fixed DLS budget for targets no branch reaches.
  static constexpr int kPolishIterations = 24;
  /// Steps that finish a closed-form answer within kPolishRadiusM [m, weighted] of the
  /// target but not within tolerance().
  static constexpr int kNearIterations = 4;
  static constexpr double kPolishRadiusM = 1e-4;
  static constexpr double kFloatPolishM = 5e-6;
  /// Position-only steps for a pose no branch reaches (dls_refine.hpp, position_refine).
  static constexpr int kReachIterations = 24;
  /// Weight of 1 rad of orientation error against position [m] when comparing answers.
  static constexpr double kOrientationScaleM = 0.2;

 private:
  /// a is the better answer than b: a better status first (kSolved, then the position
  /// reached, then kOutOfReach), then the smaller weighted error.
  static bool better(const IkResult<S, 7>& a, const IkResult<S, 7>& b) noexcept {
    const auto rank = [](IkStatus st) {
      return st == IkStatus::kSolved ? 0 : (st == IkStatus::kOrientationUnreachable ? 1 : 2);
    };
    return rank(a.status) != rank(b.status) ? rank(a.status) < rank(b.status)
                                            : weighted(a) < weighted(b);
  }
  static constexpr bool is_double() noexcept { return math::ScalarTraits<S>::kEpsilon < 1e-10; }
  static S weighted(const IkResult<S, 7>& r) noexcept {
    return r.position_error_m + math::from_double<S>(kOrientationScaleM) * r.orientation_error_rad;
  }
  static S max_step(const Joints& a, const Joints& b) noexcept {
    S m = S(0);
    for (std::size_t i = 0; i < 7; ++i) {
      m = math::max(m, math::abs(a[i] - b[i]));
    }
    return m;
  }
  static Joints lowers(const ChainKinematics<S, 7>& c) noexcept {
    Joints l{};
    for (std::size_t i = 0; i < 7; ++i) {
      l[i] = c.lower(i);
    }
    return l;
  }
  static Joints uppers(const ChainKinematics<S, 7>& c) noexcept {
    Joints u{};
    for (std::size_t i = 0; i < 7; ++i) {
      u[i] = c.upper(i);
    }
    return u;
  }

  ChainKinematics<S, 7> chain_;
  detail::SrsCore<S> core_;
};

}  // namespace teleop::kinematics
