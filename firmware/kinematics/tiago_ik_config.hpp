#pragma once
// The bounds and tolerances of the TIAGo IK search (tiago_ik.hpp): the configuration
// struct, its per-scalar defaults and the microcontroller profile's configuration.

#include "firmware/kinematics/ik_result.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::kinematics {

/// The fixed bounds of the q1 search (docs/ik_tiago.md has what the defaults give). Worst case:
/// (1 + 2 local_steps + 2 bisection_steps) + 8 (scan_intervals + 2) + golden_candidates
/// (golden_steps + 2) branch evaluations, then dls_iterations DLS steps.
struct TiagoIkConfig {
  int scan_intervals = 128;       ///< q1's range in this many steps (power of two, <= 128)
  int local_steps = 8;            ///< warm: q1 steps tried each side of q_prev[0]
  double local_step_rad = 0.015;  ///< warm: their size [rad]
  int bisection_steps = 10;       ///< moving a found q1 back toward q_prev[0]
  int golden_steps = 18;          ///< per refined (branch, sample) pair
  int golden_candidates = 16;     ///< how many pairs are refined when no sample is feasible
  int dls_iterations = 30;        ///< nearest-pose refinement when nothing is feasible
  double warm_jump_rad = 0.35;    ///< the warm answer is taken if no joint moves more [rad]
  /// warm: q1 moves when the score (limit margin [rad], reach) falls below this
  double limit_band_rad = 0.005;
  /// Per-solve budget of branch evaluations for stages 3 and 4 (a scan sample costs 1 plus
  /// its complete branches; stages 1-2 count too). When it runs out the search stops with
  /// what it has (the nearest feasible answer so far, else stage 5 from the best candidate).
  /// The default never binds (the worst case is about 2,500); see default_tiago_ik_config.
  int max_evaluations = 4096;
  /// A joint this far outside its soft limit, or an elbow this far past its reach, counts
  /// as on it (and is clamped there), as a fraction of the kSolved tolerance: the closed
  /// form recovers a configuration on a limit or at full stretch with rounding of either
  /// sign, and without the slack such targets (a pose built at a limit) have no feasible q1.
  double slack_fraction = 0.1;
  /// The singular stage (tiago_ik_singular.hpp), when the scan found nothing feasible: for
  /// this many arm branches (of 4) whose grid samples came nearest the wrist singularity
  /// (sine below singular_sin) with joints 1-4 and 6 feasible, q1 is moved onto the
  /// singularity (golden section on its squared sine, singular_steps steps), q5 / q7 split
  /// inside the limits, and the answer polished by polish_iterations DLS iterations.
  int singular_candidates = 4;
  int singular_steps = 40;
  double singular_sin = 0.5;
  int polish_iterations = 6;
  /// Stage 4: a refined pair whose best score is above -polish_window_rad (nearly feasible)
  /// is polished the same way.
  double polish_window_rad = 0.01;
  /// The scan's samples only where the elbow reaches (tiago_ik_q1_grid.hpp), not over q1's
  /// whole range.
  bool elbow_intervals = true;
  /// Stage 4 ranks every (sample, branch) pair by score, not only the grid's local maxima:
  /// a window of a point (two limits crossing) between samples is a local maximum of the
  /// score only at its own scale.
  bool rank_all = true;
};

/// The configuration TiagoArmIk<S> uses by default. In fixed point (the microcontroller
/// profile, docs/ik_tiago.md) the work per solve is bounded for a tick's instruction budget:
/// 96 evaluations for the scan and refinement (about 12 coarse-to-fine samples of q1), local
/// steps of 5 mrad without the bisection (q1 moves to the first 5 mrad step that leaves the
/// band: 2 evaluations a tick along a limit instead of 12), 4 x 10 golden-section steps and
/// 8 DLS iterations. float and double keep the full search.
template <class S>
constexpr TiagoIkConfig default_tiago_ik_config() noexcept {
  TiagoIkConfig c{};
  if constexpr (math::ScalarTraits<S>::kIsFixedPoint) {
    c.max_evaluations = 96;
    c.bisection_steps = 0;
    c.local_step_rad = 0.005;
    c.golden_candidates = 4;
    c.golden_steps = 10;
    c.dls_iterations = 8;
    c.slack_fraction = 0.0;
    c.singular_candidates = 0;
    c.polish_iterations = 0;
    c.elbow_intervals = false;
    c.rank_all = false;
  } else if constexpr (sizeof(S) < sizeof(double)) {
    // float: 2e-6 rad, above its rounding, well below the 1e-5 a caller may ask of it.
    c.slack_fraction = 0.02;
  }
  return c;
}

/// The configuration of the microcontroller profile (profiles::TiagoMcuProfile), whatever
/// the scalar: the fixed-point bounds above, and a warm answer trusted up to
/// warm_jump_rad = 1 rad (just under the controller's IK jump rejection) instead of
/// 0.35. When the hand outruns the joints' speed limits the command lags, and the warm
/// answer for the moving target is far from it: the full search then scans for a nearer
/// branch every tick, which a microcontroller tick cannot afford; here the warm answer is
/// taken and the speed limits move the arm toward it (docs/targets.md).
inline constexpr TiagoIkConfig kTiagoMcuIkConfig = [] {
  TiagoIkConfig c = default_tiago_ik_config<math::Q16_16>();
  c.warm_jump_rad = 1.0;
  return c;
}();

/// Tolerances for kSolved on scalar S: 1e-9 in double, about 1e-4 in float.
template <class S>
IkTolerance<S> default_ik_tolerance() noexcept {
  const double e = 800.0 * math::ScalarTraits<S>::kEpsilon;
  const double t = e > 1e-9 ? e : 1e-9;
  return IkTolerance<S>{math::from_double<S>(t), math::from_double<S>(t)};
}

}  // namespace teleop::kinematics
