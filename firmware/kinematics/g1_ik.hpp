#pragma once
// IK of the Unitree G1 arm. Its wrist is not spherical (pitch and yaw axes 46 mm apart) and
// its shoulder only nearly so (13.8 / 6.2 mm offsets), so no closed form exists. The exact
// S-R-S closed form of its nearest S-R-S model (same axis directions, axes 1-3 and 5-7 moved
// to meet in their least-squares centres) gives seeds that a fixed-iteration damped-least-
// squares refinement with joint limits brings onto the exact chain. Seeds, in this order,
// until one converges: q_prev itself when its pose is near the target (tracking), the model's
// closed-form choice (branch nearest q_prev, psi nearest psi_prev inside the feasible
// intervals), raw and then corrected (the model solved again for a target corrected by the
// model's error at that answer), the other feasible model branches at their own psi,
// corrected, then all 8 model branches at psi_prev, psi_prev +- pi/2 and psi_prev + pi.
// Worst case: kMaxIterations DLS steps (corrections counted), then kReachIterations x 3
// position-only steps when nothing converged; no randomness.
// docs/ik.md.

#include <array>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/detail/ik_input.hpp"
#include "firmware/kinematics/detail/srs_core.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::kinematics {

template <class S>
class G1ArmIk {
 public:
  using Joints = std::array<S, 7>;

  /// DLS steps from each seed.
  static constexpr int kIterations = 16;
  /// Extra steps for a seed that ended within kPolishRadiusM [m, weighted] of the target.
  static constexpr int kPolishIterations = 16;
  static constexpr double kPolishRadiusM = 1e-3;
  /// The refinement stops within this [m and rad] in double: a quarter of tolerance(), so
  /// that the quadratic convergence's last step (1e-11 -> 1e-16) is not paid for.
  static constexpr double kConvergeDouble = 2.5e-10;
  /// Arm angles tried with every model branch.
  static constexpr int kPsiSeeds = 4;
  /// Seeds at most: q_prev, then 8 branches at kPsiSeeds arm angles.
  static constexpr int kMaxSeeds = 1 + 8 * kPsiSeeds;
  /// The cap on the work: DLS steps over all seeds of one solve.
  static constexpr int kMaxIterations = 800;
  /// Corrected-target model solves per seed (corrected()), and the weighted error [m] below
  /// which the DLS takes over.
  static constexpr int kCorrections = 4;
  static constexpr double kHandoverM = 1e-4;
  /// What one corrected-target model solve counts against kMaxIterations [DLS steps].
  static constexpr int kCorrectionCost = 4;
  /// Position-only steps for a pose not reached (dls_refine.hpp, position_refine).
  static constexpr int kReachIterations = 24;
  /// q_prev seeds the refinement directly when its pose is this near the target
  /// [m, weighted with kOrientationScaleM per rad].
  static constexpr double kWarmRadiusM = 0.08;
  static constexpr double kOrientationScaleM = 0.2;

  /// Converts the spec once: the exact chain and its S-R-S model.
  explicit G1ArmIk(const ArmSpec& spec) noexcept
      : chain_(spec),
        model_geometry_(detail::srs_geometry_from_chain(chain_, true)),
        model_(model_geometry_, lowers(chain_), uppers(chain_)) {
    for (std::size_t i = 0; i < 7; ++i) {
      mid_[i] = (chain_.lower(i) + chain_.upper(i)) / S(2);
    }
  }

  /// target: grasping-point pose in the torso_link frame; q_prev: previous joints or a
  /// mid-range seed [rad]. Bounded work; q always inside the soft limits. When no seed
  /// converges, the best answer found (least weighted error) is returned with its status.
  IkResult<S, 7> solve(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    const Joints q0 = detail::sanitize_seed(chain_, q_prev);
    if (!detail::valid_target(target)) {
      return detail::invalid_input_result(q0);
    }
    const IkResult<S, 7> best = search(target, q0);
    if (best.status == IkStatus::kSolved) {
      return best;
    }
    // The pose is not reached: reach for the position alone (kOrientationUnreachable when it
    // is reached), from the best answer, then q_prev, then mid-range (a position-only
    // descent can stop in a local minimum at a limit); else keep the least weighted error,
    // orientation held (kOutOfReach).
    const std::array<Joints, 3> starts{best.q, q0, mid_};
    for (const Joints& start : starts) {
      const IkResult<S, 7> p = position_refine(
          chain_, target, start, kReachIterations, math::from_double<S>(1e-6),
          math::from_double<S>(0.3), math::from_double<S>(is_double() ? 1e-13 : 2e-6), tolerance());
      if (p.status == IkStatus::kOrientationUnreachable) {
        return p;
      }
    }
    return best;
  }

  const ChainKinematics<S, 7>& chain() const noexcept { return chain_; }

 private:
  IkResult<S, 7> search(const math::Pose<S>& target, const Joints& q0) const noexcept {
    IkResult<S, 7> best;
    bool have = false;
    int budget = kMaxIterations;
    const auto attempt = [&](const Joints& seed) {
      const IkResult<S, 7> r = refine(target, seed, budget);
      if (!have || weighted(r) < weighted(best)) {
        best = r;
        have = true;
      }
      return r.status == IkStatus::kSolved;
    };
    // Tracking: q_prev itself when its pose is within kWarmRadiusM of the target (the first
    // step measures that, so the check costs no FK of its own).
    {
      const IkResult<S, 7> r = refine(target, q0, budget, math::from_double<S>(kWarmRadiusM));
      if (r.status == IkStatus::kSolved) {
        return r;
      }
      best = r;
      have = true;
    }
    // The model's closed-form choice (branch nearest q_prev, psi nearest psi_prev inside the
    // feasible intervals), then the other branches at their own feasible psi nearest
    // psi_prev, nearest q_prev first.
    const detail::SrsSetup<S> setup = model_.setup(target, q0);
    detail::SrsCandidate<S> c = model_.previous_branch_at_previous_psi(setup, q0);
    if (!c.feasible) {
      c = model_.best_in_intervals(setup, q0);
    }
    if (!c.feasible) {
      c = model_.least_violating(setup, q0);
    }
    if (attempt(c.q) || attempt(corrected(target, c.q, budget))) {
      return best;
    }
    std::array<detail::SrsCandidate<S>, 8> seeds{};
    model_.branch_candidates(setup, q0, seeds);
    sort_seeds(seeds);
    for (const detail::SrsCandidate<S>& sd : seeds) {
      if (!sd.feasible || budget <= 0) {
        break;
      }
      if (sd.q != c.q && attempt(corrected(target, sd.q, budget))) {
        return best;
      }
    }
    // Then every branch of the model at psi_prev, psi_prev + pi/2, - pi/2 and + pi: at each,
    // the in-limit ones first and nearest q_prev first. Clamped (out-of-limit) model answers
    // are seeds too: the exact chain's solution is often just inside where the model's is
    // just outside.
    for (int k = 0; k < kPsiSeeds; ++k) {
      const int m = (k + 1) / 2;
      const S offset = S(k % 2 == 1 ? m : -m) * math::pi<S>() / S(2);
      for (int bi = 0; bi < 8; ++bi) {
        seeds[static_cast<std::size_t>(bi)] = model_.branch_at_offset(setup, bi, offset, q0);
      }
      sort_seeds(seeds);
      for (const detail::SrsCandidate<S>& sd : seeds) {
        if (budget <= 0) {
          return best;
        }
        if (attempt(sd.q)) {
          return best;
        }
      }
    }
    return best;
  }

 public:
  /// The S-R-S model the seeds come from (for tests and docs).
  const detail::SrsGeometry<S>& model() const noexcept { return model_geometry_; }

  /// Tolerances of kSolved: 1e-9 m / 1e-9 rad in double, 1e-4 in float.
  static IkTolerance<S> tolerance() noexcept {
    const double t = is_double() ? 1e-9 : 1e-4;
    return {math::from_double<S>(t), math::from_double<S>(t)};
  }

 private:
  static constexpr bool is_double() noexcept { return math::ScalarTraits<S>::kEpsilon < 1e-10; }

  /// The model's forward kinematics (product of exponentials of its axes through S, E0, W0).
  math::Pose<S> model_fk(const Joints& q) const noexcept {
    const detail::SrsGeometry<S>& g = model_geometry_;
    const math::Mat3<S> r123 = math::axis_angle_to_matrix(g.axis[0], q[0]) *
                               math::axis_angle_to_matrix(g.axis[1], q[1]) *
                               math::axis_angle_to_matrix(g.axis[2], q[2]);
    const math::Mat3<S> r4 = math::axis_angle_to_matrix(g.axis[3], q[3]);
    const math::Mat3<S> r567 = math::axis_angle_to_matrix(g.axis[4], q[4]) *
                               math::axis_angle_to_matrix(g.axis[5], q[5]) *
                               math::axis_angle_to_matrix(g.axis[6], q[6]);
    math::Vec3<S> x = r567 * math::Vec3<S>(g.tool.translation - g.wrist) + g.wrist;
    x = r4 * math::Vec3<S>(x - g.elbow) + g.elbow;
    x = r123 * math::Vec3<S>(x - g.shoulder) + g.shoulder;
    math::Pose<S> t;
    t.rotation = r123 * r4 * r567 * g.tool.rotation;
    t.translation = x;
    return t;
  }

  /// A model seed moved onto the exact chain by solving the model for a corrected target:
  /// q <- model IK(M(q) X(q)^-1 target), M the model's FK and X the exact chain's, on q's
  /// own branch at its arm angle, or the feasible arm angle nearest it (so the limits are
  /// those of the exact chain once it has converged: the model's joint angles are then the
  /// exact chain's). The offsets are small against the arm, so each step shrinks the error
  /// about tenfold; it stops below kHandoverM (the DLS takes over), when the error grows,
  /// or when the corrected target has no feasible branch.
  Joints corrected(const math::Pose<S>& target, Joints q, int& budget) const noexcept {
    S last = S(0);
    Joints kept = q;
    for (int k = 0; k < kCorrections; ++k) {
      const math::Pose<S> x = chain_.fk(q);
      const S e = math::norm(math::Vec3<S>(target.translation - x.translation)) +
                  math::from_double<S>(kOrientationScaleM) *
                      math::rotation_angle_between(x.rotation, target.rotation);
      if (k > 0 && !(e < last)) {
        return kept;
      }
      kept = q;
      last = e;
      if (e < math::from_double<S>(kHandoverM)) {
        return q;
      }
      budget -= kCorrectionCost;
      const math::Pose<S> goal = model_fk(q) * x.inverse() * target;
      const detail::SrsSetup<S> setup = model_.setup(goal, q);
      detail::SrsCandidate<S> c = model_.previous_branch_at_previous_psi(setup, q);
      if (!c.feasible) {
        c = model_.best_in_intervals(setup, q);
      }
      if (!c.feasible) {
        c = model_.previous_branch_at_previous_psi(setup, q, true);
      }
      q = c.q;
    }
    return q;
  }

  /// give_up_m > 0: a seed farther than that [m, weighted] is not refined (returned as it
  /// is, with its errors).
  IkResult<S, 7> refine(const math::Pose<S>& target, const Joints& seed, int& budget,
                        S give_up_m = S(0)) const noexcept {
    // Levenberg-Marquardt-like damping (large far away, vanishing near the answer) so that
    // the last steps converge quadratically to working precision. A seed that ended within
    // kPolishRadiusM but not to tolerance gets kPolishIterations more steps. The errors come
    // from the step that found q converged, so a converged seed costs no extra FK.
    const DlsConfig<S> cfg{kIterations, math::from_double<S>(1e-6),
                           math::from_double<S>(kOrientationScaleM), math::from_double<S>(0.3)};
    const double c = is_double() ? kConvergeDouble : 2e-6;
    const IkTolerance<S> converge{math::from_double<S>(c), math::from_double<S>(c)};
    IkResult<S, 7> r;
    r.q = seed;
    for (std::size_t i = 0; i < 7; ++i) {
      r.q[i] = math::clamp(r.q[i], chain_.lower(i), chain_.upper(i));
    }
    bool measured = false;
    int steps = 0;
    const Joints start = r.q;
    bool gave_up = false;
    const auto run = [&](int limit) {
      for (; steps < limit; ++steps) {
        --budget;
        if (!dls_iteration_measured(chain_, target, r.q, cfg, S(1), converge, r.position_error_m,
                                    r.orientation_error_rad, measured)) {
          return;
        }
        if (steps == 0 && give_up_m > S(0) && weighted(r) > give_up_m) {
          gave_up = true;
          return;
        }
      }
    };
    run(kIterations);
    if (gave_up) {
      r.q = start;
      r.status = classify(r.position_error_m, r.orientation_error_rad, tolerance());
      return r;
    }
    if (!measured) {
      pose_error(chain_, r.q, target, r.position_error_m, r.orientation_error_rad);
    }
    if (!measured && weighted(r) < math::from_double<S>(kPolishRadiusM)) {
      run(kIterations + kPolishIterations);
      if (!measured) {
        pose_error(chain_, r.q, target, r.position_error_m, r.orientation_error_rad);
      }
    }
    r.status = classify(r.position_error_m, r.orientation_error_rad, tolerance());
    return r;
  }

  // Feasible first, then nearest q_prev (insertion sort of 8).
  static void sort_seeds(std::array<detail::SrsCandidate<S>, 8>& s) noexcept {
    const auto before = [](const detail::SrsCandidate<S>& a, const detail::SrsCandidate<S>& b) {
      return a.feasible != b.feasible ? a.feasible : a.cost < b.cost;
    };
    for (std::size_t i = 1; i < s.size(); ++i) {
      const detail::SrsCandidate<S> x = s[i];
      std::size_t j = i;
      while (j > 0 && before(x, s[j - 1])) {
        s[j] = s[j - 1];
        --j;
      }
      s[j] = x;
    }
  }

  static S weighted(const IkResult<S, 7>& r) noexcept {
    return r.position_error_m + math::from_double<S>(kOrientationScaleM) * r.orientation_error_rad;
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
  detail::SrsGeometry<S> model_geometry_;
  detail::SrsCore<S> model_;
  Joints mid_{};
};

}  // namespace teleop::kinematics
