#pragma once
// Stage 3b of the TIAGo q1 search (tiago_ik_search.hpp): the wrist singularity. At q6 = 0
// the axes of joints 5 and 7 are parallel and only q5 + q7 (or q5 - q7) is fixed, so any
// split inside the limits solves the target; but only at the one q1 where the forearm axis
// lies on the target's joint-7 axis. Away from it the wrist is determined and its q5 / q7 are
// those of a far split (they swing through half a turn within a few micro-radians of q1 for
// a near-singular target), so a target whose in-limit splits are all near the singularity
// has a feasible q1 window far narrower than any grid. The scan records, per arm branch
// (elbow and shoulder solution), its sample nearest the singularity with joints 1-4 and 6
// feasible; here q1 is moved onto the singularity by golden section on the squared sine of
// the wrist's distance from it (smooth, quadratic about its minimum), q5 / q7 are split
// inside the limits nearest the seed (split_wrist), and the answer, exact to the golden
// section's precision, is polished by a few DLS iterations.

#include <cstddef>

#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_job.hpp"
#include "firmware/kinematics/tiago_ik_refine.hpp"

namespace teleop::kinematics::tiago_ik_detail {

template <class S>
class Search;

/// Smallest limit margin of joints 1-4 and 6 [rad] (q in its limits already wrapped).
template <class S>
S arm_margin(const Geometry<S>& g, const Joints<S>& q) noexcept {
  S m = math::min(q[5] - g.lo[5], g.hi[5] - q[5]);
  for (std::size_t i = 0; i < 4; ++i) {
    m = math::min(m, math::min(q[i] - g.lo[i], g.hi[i] - q[i]));
  }
  return m;
}

/// The singular stage's steps over a job of `s`.
template <class S>
struct Singular {
  using Job = TiagoIkJob<S>;
  using Stage = typename Job::Stage;

  /// Forgets the samples recorded (a scan starts).
  static void reset(const Search<S>& s, Job& j) noexcept {
    j.sing_sin2_.fill(s.singular_sin2_);
    j.sing_q1_.fill(S(0));
    j.sing_tried_ = 0;
  }

  /// Records a scan sample's candidate when it is its arm branch's nearest the singularity
  /// so far with everything but q5 / q7 feasible.
  static void track(const Search<S>& s, Job& j, const Candidate<S>& c) noexcept {
    if (!c.complete || c.reach < S(0) || arm_margin(s.geo_, c.q) < S(0)) {
      return;
    }
    const std::size_t a = c.branch & 3U;
    if (c.wrist_sin2 < j.sing_sin2_[a]) {
      j.sing_sin2_[a] = c.wrist_sin2;
      j.sing_q1_[a] = c.q[0];
    }
  }

  /// The next recorded arm branch, nearest the singularity first; none left: stage 4.
  static void next(const Search<S>& s, Job& j) noexcept {
    std::size_t a = 4;
    for (std::size_t i = 0; i < 4; ++i) {
      if (j.sing_sin2_[i] < s.singular_sin2_ && (a == 4 || j.sing_sin2_[i] < j.sing_sin2_[a])) {
        a = i;
      }
    }
    if (a == 4 || j.sing_tried_ >= s.config_.singular_candidates ||
        j.spent_ >= s.config_.max_evaluations) {
      return Refine<S>::begin(s, j);
    }
    ++j.sing_tried_;
    j.sing_sin2_[a] = s.singular_sin2_;  // tried
    typename Job::Golden& g = j.golden_;
    g.branch = static_cast<std::uint8_t>(a);
    grid_bracket(j.grid_, j.sing_q1_[a], g.a, g.b);
    g.step = -1;
    j.stage_ = Stage::kSingular;
  }

  /// Golden-section minimisation of the arm branch's squared wrist sine over its bracket
  /// (the bracket: two evaluations; then one a section); at its end the split answer.
  static void step(const Search<S>& s, Job& j) noexcept {
    typename Job::Golden& g = j.golden_;
    const S ratio = s.golden_ratio_;
    if (g.step < 0) {
      g.x1 = g.b - ratio * (g.b - g.a);
      g.x2 = g.a + ratio * (g.b - g.a);
      g.c1 = solve_branch(s.geo_, j.target_, g.x1, g.branch, j.seed_);
      g.c2 = solve_branch(s.geo_, j.target_, g.x2, g.branch, j.seed_);
      j.spent_ += 2;
      g.step = 0;
      return;
    }
    if (g.c1.wrist_sin2 < g.c2.wrist_sin2) {
      g.b = g.x2;
      g.x2 = g.x1;
      g.c2 = g.c1;
      g.x1 = g.b - ratio * (g.b - g.a);
      g.c1 = solve_branch(s.geo_, j.target_, g.x1, g.branch, j.seed_);
    } else {
      g.a = g.x1;
      g.x1 = g.x2;
      g.c1 = g.c2;
      g.x2 = g.a + ratio * (g.b - g.a);
      g.c2 = solve_branch(s.geo_, j.target_, g.x2, g.branch, j.seed_);
    }
    ++j.spent_;
    if (++g.step < s.config_.singular_steps) {
      return;
    }
    const S q1 = g.c1.wrist_sin2 < g.c2.wrist_sin2 ? g.x1 : g.x2;
    // Split at any distance from the singularity: the golden section's precision.
    const Candidate<S> c = solve_branch(s.geo_, j.target_, q1, g.branch, j.seed_, S(2));
    ++j.spent_;
    if (!c.feasible()) {
      return next(s, j);
    }
    s.start_point(j, c);
    j.dls_iteration_ = 0;
    j.polish_refine_ = false;
    j.stage_ = Stage::kPolish;
  }

  /// One DLS iteration of the split answer (or of stage 4's nearly feasible one); converged:
  /// the answer, else the stage's next branch (or ranked pair).
  static void polish_step(const Search<S>& s, Job& j) noexcept {
    const bool more = dls_iteration(s.chain_, j.goal_, j.dls_q_, s.polish_, S(0), s.tol_);
    if (more && ++j.dls_iteration_ < s.config_.polish_iterations) {
      return;
    }
    S pe = S(0);
    S oe = S(0);
    pose_error(s.chain_, j.dls_q_, j.goal_, pe, oe);
    if (classify(pe, oe, s.tol_) == IkStatus::kSolved) {
      return s.finish(j, j.dls_q_);
    }
    if (j.polish_refine_) {
      return Refine<S>::next_pair(s, j);
    }
    next(s, j);
  }
};

}  // namespace teleop::kinematics::tiago_ik_detail
