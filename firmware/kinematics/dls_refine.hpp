#pragma once
// Damped-least-squares refinement on an exact chain, with joint limits, for a fixed number
// of iterations: the numerical stage for arms with no closed form (G1), seeded by an
// analytic solution of a nearby model. Work is bounded by `iterations`; no randomness.

#include <array>
#include <cstddef>

#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::kinematics {

template <class S>
struct DlsConfig {
  int iterations;         ///< fixed upper bound on the work
  S damping;              ///< lambda [m]: keeps steps bounded near singularities
  S orientation_scale_m;  ///< weight of 1 rad of orientation error, as a length [m]
  S max_step_rad;         ///< per-iteration joint step clamp [rad]
};

/// Position and orientation error of `q` against `target`.
template <class S, std::size_t N>
void pose_error(const ChainKinematics<S, N>& chain, const std::array<S, N>& q,
                const math::Pose<S>& target, S& position_error_m,
                S& orientation_error_rad) noexcept {
  const math::Pose<S> x = chain.fk(q);
  position_error_m = math::norm(math::Vec3<S>(target.translation - x.translation));
  orientation_error_rad = math::rotation_angle_between(x.rotation, target.rotation);
}

/// One damped least-squares step dq = J^T (J J^T + lambda2 I)^-1 e, scaled as a whole (so
/// its direction is kept) to at most max_step [rad] in any joint. False when the system is
/// not positive definite.
template <class S, int kN>
bool damped_step(const math::Mat<S, 6, kN>& j, const math::Vec<S, 6>& e, S lambda2, S max_step,
                 math::Vec<S, kN>& dq) noexcept {
  math::Mat<S, 6, 6> a = j * j.transpose();
  for (int i = 0; i < 6; ++i) {
    a(i, i) += lambda2;
  }
  math::Vec<S, 6> y;
  if (!math::cholesky_solve<S, 6>(a, e, y)) {
    return false;
  }
  dq = j.transpose() * y;
  S largest = S(0);
  for (int i = 0; i < kN; ++i) {
    largest = math::max(largest, math::abs(dq(i)));
  }
  if (largest > max_step) {
    dq *= max_step / largest;
  }
  return true;
}

/// Classifies a finished answer against the tolerances.
template <class S>
IkStatus classify(S position_error_m, S orientation_error_rad, const IkTolerance<S>& tol) noexcept {
  if (position_error_m <= tol.position_m) {
    return orientation_error_rad <= tol.orientation_rad ? IkStatus::kSolved
                                                        : IkStatus::kOrientationUnreachable;
  }
  return IkStatus::kOutOfReach;
}

/// One iteration of dls_refine_adaptive (below) that also writes out the errors of q at the
/// start of the step;
/// `converged` says it stopped because q is within `converge` (then they are q's final
/// errors, and the caller needs no FK of its own to classify the answer).
template <class S, std::size_t N>
bool dls_iteration_measured(const ChainKinematics<S, N>& chain, const math::Pose<S>& target,
                            std::array<S, N>& q, const DlsConfig<S>& cfg, S error_damping,
                            const IkTolerance<S>& converge, S& position_error_out,
                            S& orientation_error_out, bool& converged) noexcept {
  constexpr int kN = static_cast<int>(N);
  const S w = cfg.orientation_scale_m;
  std::array<math::Pose<S>, N + 1> f{};
  chain.frames(q, f);
  const math::Vec3<S> p = f[N].translation;
  const math::Vec3<S> ep = target.translation - p;
  const math::Vec3<S> eo =
      math::rotation_log(math::Mat3<S>(target.rotation * f[N].rotation.transpose()));
  position_error_out = math::norm(ep);
  orientation_error_out = math::norm(eo);
  converged = position_error_out <= converge.position_m &&
              orientation_error_out <= converge.orientation_rad;
  if (converged) {
    return false;
  }
  math::Mat<S, 6, kN> j;
  for (int i = 0; i < kN; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const math::Vec3<S> z = f[ui].rotation * chain.axis(ui);
    const math::Vec3<S> lin = z.cross(math::Vec3<S>(p - f[ui].translation));
    j.template block<3, 1>(0, i) = lin;
    j.template block<3, 1>(3, i) = z * w;
  }
  math::Vec<S, 6> e;
  e.template head<3>() = ep;
  e.template tail<3>() = eo * w;
  const S lambda2 = cfg.damping * cfg.damping + error_damping * e.squaredNorm();
  math::Vec<S, kN> dq;
  if (!damped_step<S, kN>(j, e, lambda2, cfg.max_step_rad, dq)) {
    return false;
  }
  // Joints the step would push through a limit are locked there (moved onto it) and the
  // step is solved again with the others, so that a limit does not stall the refinement
  // while redundant joints can still do the work.
  bool locked = false;
  for (int i = 0; i < kN; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const S next = q[ui] + dq(i);
    if (next < chain.lower(ui) || chain.upper(ui) < next) {
      const S to_limit = math::clamp(next, chain.lower(ui), chain.upper(ui)) - q[ui];
      e -= j.col(i) * to_limit;
      q[ui] += to_limit;
      j.col(i).setZero();
      locked = true;
    }
  }
  if (locked && !damped_step<S, kN>(j, e, lambda2, cfg.max_step_rad, dq)) {
    return false;
  }
  for (int i = 0; i < kN; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    q[ui] = math::clamp(q[ui] + dq(i), chain.lower(ui), chain.upper(ui));
  }
  return true;
}

/// One iteration of dls_refine_adaptive (below) on q, which must be inside the soft limits
/// and stays there. False when the refinement stops: q is within `converge`, or a step's
/// system is singular. Exposed so that a solver whose work is cut into slices
/// (TiagoArmIk::resume) runs the same iterations one at a time.
template <class S, std::size_t N>
bool dls_iteration(const ChainKinematics<S, N>& chain, const math::Pose<S>& target,
                   std::array<S, N>& q, const DlsConfig<S>& cfg, S error_damping,
                   const IkTolerance<S>& converge) noexcept {
  S position_error = S(0);
  S orientation_error = S(0);
  bool converged = false;
  return dls_iteration_measured(chain, target, q, cfg, error_damping, converge, position_error,
                                orientation_error, converged);
}

/// Refines `q` toward `target` (tool pose in the chain base frame). q stays inside the soft
/// limits throughout; the result carries the final errors and status. The damping is
/// lambda^2 = damping^2 + error_damping |e|^2 (e the weighted 6-D error [m]): with
/// error_damping > 0 it is Levenberg-Marquardt-like (Sugihara 2011), large far from the
/// target where the linearisation is poor and vanishing near it, so that the last
/// iterations converge quadratically to working precision. `converge` stops the iteration;
/// `tol` classifies the answer.
template <class S, std::size_t N>
IkResult<S, N> dls_refine_adaptive(const ChainKinematics<S, N>& chain, const math::Pose<S>& target,
                                   std::array<S, N> q, const DlsConfig<S>& cfg, S error_damping,
                                   const IkTolerance<S>& converge,
                                   const IkTolerance<S>& tol) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    q[i] = math::clamp(q[i], chain.lower(i), chain.upper(i));
  }
  for (int it = 0; it < cfg.iterations; ++it) {
    if (!dls_iteration(chain, target, q, cfg, error_damping, converge)) {
      break;
    }
  }
  IkResult<S, N> r;
  r.q = q;
  pose_error(chain, q, target, r.position_error_m, r.orientation_error_rad);
  r.status = classify(r.position_error_m, r.orientation_error_rad, tol);
  return r;
}

/// Reaches for the target's position alone from q (inside the limits): up to `iterations`
/// damped steps on the 3-D position error (lambda^2 = damping^2 + |e|^2, joints locked at the
/// limits they would cross, as dls_iteration), stopping within converge_m [m]. The answer
/// a solver returns when the full pose is out of reach: if the position is reached it is
/// kOrientationUnreachable (position exact, orientation as near q's as the minimum-norm
/// steps leave it), else kOutOfReach.
template <class S, std::size_t N>
IkResult<S, N> position_refine(const ChainKinematics<S, N>& chain, const math::Pose<S>& target,
                               std::array<S, N> q, int iterations, S damping, S max_step,
                               S converge_m, const IkTolerance<S>& tol) noexcept {
  constexpr int kN = static_cast<int>(N);
  for (std::size_t i = 0; i < N; ++i) {
    q[i] = math::clamp(q[i], chain.lower(i), chain.upper(i));
  }
  for (int it = 0; it < iterations; ++it) {
    std::array<math::Pose<S>, N + 1> f{};
    chain.frames(q, f);
    const math::Vec3<S> p = f[N].translation;
    math::Vec3<S> e = target.translation - p;
    if (math::norm(e) <= converge_m) {
      break;
    }
    math::Mat<S, 3, kN> j;
    for (int i = 0; i < kN; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const math::Vec3<S> z = f[ui].rotation * chain.axis(ui);
      j.col(i) = z.cross(math::Vec3<S>(p - f[ui].translation));
    }
    const S lambda2 = damping * damping + e.squaredNorm();
    math::Vec<S, kN> dq;
    bool ok = true;
    for (int pass = 0; pass < 2 && ok; ++pass) {
      math::Mat<S, 3, 3> a = j * j.transpose();
      for (int i = 0; i < 3; ++i) {
        a(i, i) += lambda2;
      }
      math::Vec<S, 3> y;
      ok = math::cholesky_solve<S, 3>(a, e, y);
      if (!ok) {
        break;
      }
      dq = j.transpose() * y;
      S largest = S(0);
      for (int i = 0; i < kN; ++i) {
        largest = math::max(largest, math::abs(dq(i)));
      }
      if (largest > max_step) {
        dq *= max_step / largest;
      }
      bool locked = false;
      for (int i = 0; pass == 0 && i < kN; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const S next = q[ui] + dq(i);
        if (next < chain.lower(ui) || chain.upper(ui) < next) {
          const S to_limit = math::clamp(next, chain.lower(ui), chain.upper(ui)) - q[ui];
          e -= math::Vec3<S>(j.col(i) * to_limit);
          q[ui] += to_limit;
          j.col(i).setZero();
          locked = true;
        }
      }
      if (!locked) {
        break;
      }
    }
    if (!ok) {
      break;
    }
    for (int i = 0; i < kN; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      q[ui] = math::clamp(q[ui] + dq(i), chain.lower(ui), chain.upper(ui));
    }
  }
  IkResult<S, N> r;
  r.q = q;
  pose_error(chain, q, target, r.position_error_m, r.orientation_error_rad);
  r.status = classify(r.position_error_m, r.orientation_error_rad, tol);
  return r;
}

/// Refines `q` toward `target` with constant damping; stops once within `tol`.
template <class S, std::size_t N>
IkResult<S, N> dls_refine(const ChainKinematics<S, N>& chain, const math::Pose<S>& target,
                          std::array<S, N> q, const DlsConfig<S>& cfg,
                          const IkTolerance<S>& tol) noexcept {
  return dls_refine_adaptive(chain, target, q, cfg, S(0), tol, tol);
}

}  // namespace teleop::kinematics
