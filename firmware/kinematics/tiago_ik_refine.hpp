#pragma once
// Stage 4 of the TIAGo q1 search (tiago_ik_search.hpp): when no grid sample is feasible,
// any feasible q1 window is narrower than the grid step. Each branch's local maxima of the
// score along the grid, best first, are refined by golden-section search on their two grid
// intervals. The grid is walked again in natural order with a three-sample window, so that
// no table of every sample's scores is kept; a budget cut leaves the maxima found so far.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_job.hpp"

namespace teleop::kinematics::tiago_ik_detail {

template <class S>
class Search;

/// Stage 4's steps over a job of `s` (its ranking walk, then its golden sections).
template <class S>
struct Refine {
  using Job = TiagoIkJob<S>;
  using Stage = typename Job::Stage;

  /// Starts stage 4 after a scan that found nothing feasible.
  static void begin(const Search<S>& s, Job& j) noexcept {
    j.ranked_ = typename Job::Ranked{};
    j.window_ = {};
    j.sample_.all = {};
    j.k_ = 0;
    j.stage_ = Stage::kRank;
    next_rank_sample(s, j);
  }

  /// One ranking step: the current sample's next step; once it is complete, the sample
  /// before it offers its maxima.
  static void rank_step(const Search<S>& s, Job& j) noexcept {
    if (!s.sample_step(j)) {
      return;
    }
    j.spent_ += 1 + j.sample_.complete;
    offer_maxima(s, j);
    next_rank_sample(s, j);
  }

  /// Golden-section maximisation of one branch's score over a ranked sample's
  /// neighbourhood, kept as a bracketing triple (a, x1, b) with x1 the best point so far,
  /// starting at the sample itself (a local maximum of the grid): it never ends below the
  /// sample, and a score that is not unimodal over the bracket (a branch swap, a kink
  /// where two limits cross) still converges to a local maximum. Stops at the first
  /// feasible point. One step: the sample (one evaluation), then one evaluation a section.
  static void golden_step(const Search<S>& s, Job& j) noexcept {
    typename Job::Golden& g = j.golden_;
    if (g.step < 0) {
      g.x1 = s.grid_q1(j, j.ranked_.sample[j.refine_]);
      g.branch = j.ranked_.branch[j.refine_];
      grid_bracket(j.grid_, g.x1, g.a, g.b);
      g.c1 = evaluate(s, j, g.x1);
      ++j.spent_;
      g.step = 0;
    } else {
      // The probe goes into the larger side, 0.382 of the way.
      const S inner = S(1) - s.golden_ratio_;
      const bool right = g.b - g.x1 > g.x1 - g.a;
      const S u = right ? g.x1 + inner * (g.b - g.x1) : g.x1 - inner * (g.x1 - g.a);
      g.c2 = evaluate(s, j, u);
      if (g.c2.score() > g.c1.score()) {
        (right ? g.a : g.b) = g.x1;
        g.x1 = u;
        g.c1 = g.c2;
      } else {
        (right ? g.b : g.a) = u;
      }
      ++g.step;
      ++j.spent_;
    }
    g.best = g.c1;
    // The loop test of the next section (or the end of this pair).
    if (g.step < s.config_.golden_steps && j.spent_ < s.config_.max_evaluations &&
        !g.best.feasible()) {
      return;  // the next section
    }
    if (g.best.feasible()) {
      return s.finish(j, g.best.q);
    }
    if (g.best.score() > j.best_any_.score()) {
      j.best_any_ = g.best;
    }
    // Nearly feasible (a window of a point, where two limits cross): polished by DLS
    // (Singular::polish_step), which comes back to next_pair when it does not converge.
    if (Search<S>::kFullSearch && s.config_.polish_iterations > 0 && g.best.complete &&
        g.best.score() > -s.polish_window_) {
      s.start_point(j, g.best);
      j.dls_iteration_ = 0;
      j.polish_refine_ = true;
      j.stage_ = Stage::kPolish;
      return;
    }
    next_pair(s, j);
  }

  /// The refined pair's branch at q1: with rank_all, the better of its two wrist solutions
  /// (a pair cut before its wrist was ranked for its elbow and shoulder only).
  static Candidate<S> evaluate(const Search<S>& s, const Job& j, S q1) noexcept {
    if constexpr (Search<S>::kFullSearch) {
      if (s.config_.rank_all) {
        return solve_best_wrist(s.geo_, j.target_, q1, j.golden_.branch, j.seed_);
      }
    }
    return solve_branch(s.geo_, j.target_, q1, j.golden_.branch, j.seed_);
  }

  /// The next ranked pair (none left: stage 5).
  static void next_pair(const Search<S>& s, Job& j) noexcept {
    j.golden_.step = -1;
    j.stage_ = Stage::kGolden;
    ++j.refine_;
    if (!(j.refine_ < j.refine_count_ && j.spent_ < s.config_.max_evaluations)) {
      s.begin_nearest(j, j.best_any_);
    }
  }

 private:
  /// The ranking walk: sample k is evaluated (unless k = n + 1), then sample k - 1, whose
  /// neighbours are now known, offers its local maxima. Steps as in the scan.
  static void next_rank_sample(const Search<S>& s, Job& j) noexcept {
    const int n = s.config_.scan_intervals;
    while (j.k_ <= n + 1) {
      if (j.k_ <= n) {
        if (j.spent_ >= s.config_.max_evaluations) {
          break;
        }
        s.begin_sample(j, s.grid_q1(j, j.k_));
        return;
      }
      offer_maxima(s, j);  // k = n + 1: the last sample, no evaluation
    }
    begin_golden(s, j);
  }

  /// Sample k - 1 offers the branches whose score is a local maximum along the grid; the
  /// window moves on by one sample.
  static void offer_maxima(const Search<S>& s, Job& j) noexcept {
    const int n = s.config_.scan_intervals;
    const int m = j.k_ - 1;  // the sample whose neighbours are now known
    const auto& all = j.sample_.all;
    for (std::uint8_t b = 0; m >= 0 && b < kBranches; ++b) {
      const S sc = j.window_[1][b];
      const bool left_ok = m == 0 || !(j.window_[0][b] > sc);
      const bool right_ok = m == n || !(all[b].score() > sc);
      // Branches cut together (their shared elbow or shoulder failed) have one score: one
      // of them is offered, the rest would only crowd the ranking.
      bool repeat = false;
      for (std::uint8_t c = 0; c < b && s.config_.elbow_intervals; ++c) {
        repeat = repeat || (j.window_[1][c] == sc && j.window_partial_[c] && j.window_partial_[b]);
      }
      // (rank_all: every complete pair; a partial one's score only bounds its true score.)
      const bool all_ok = s.config_.rank_all && !j.window_partial_[b];
      if ((all_ok || (left_ok && right_ok)) && !repeat) {
        j.ranked_.offer(sc, static_cast<std::uint8_t>(m), b);
      }
    }
    j.window_[0] = j.window_[1];
    for (std::uint8_t b = 0; b < kBranches; ++b) {
      j.window_[1][b] = all[b].score();
      j.window_partial_[b] = !all[b].complete;
    }
    ++j.k_;
  }

  /// After the walk: the best golden_candidates maxima are refined in turn (none: stage 5).
  static void begin_golden(const Search<S>& s, Job& j) noexcept {
    const auto limit = static_cast<std::size_t>(s.config_.golden_candidates);
    j.refine_count_ = j.ranked_.count < limit ? j.ranked_.count : limit;
    j.refine_ = 0;
    j.golden_.step = -1;
    j.stage_ = Stage::kGolden;
    if (!(j.refine_ < j.refine_count_ && j.spent_ < s.config_.max_evaluations)) {
      s.begin_nearest(j, j.best_any_);
    }
  }
};

}  // namespace teleop::kinematics::tiago_ik_detail
