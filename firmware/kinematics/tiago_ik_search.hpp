#pragma once
// The q1 search of the TIAGo IK (TiagoArmIk, tiago_ik.hpp). For a fixed q1 the other six
// joints have a closed form with up to 8 branches (tiago_ik_detail.hpp); the redundancy is
// resolved by a bounded, deterministic 1-D search over q1 that starts at the previous q1:
//   1. warm: the branch q_prev is on, at q1 = q_prev[0] (one branch's work);
//   2. local: that branch at q1 = q_prev[0] +- k * 0.015 rad, k = 1..8; the first feasible
//      step is pulled back toward q_prev[0] by false position (q1 moves no more than it must);
//   3. scan: 129 q1 samples over the q1 the elbow reaches (tiago_ik_q1_grid.hpp) in
//      coarse-to-fine (bit-reversed) order, then a few special q1 (interval ends, q4 at a
//      limit), all 8 branches each (a subtree is cut as soon as its elbow or shoulder
//      fails); cold: the nearest feasible branch of the first sample that has one; warm: the
//      feasible answer nearest q_prev over all samples;
//   3b. singular (tiago_ik_singular.hpp): q1 moved onto the wrist singularity of the arm
//      branches that came nearest it, q5 / q7 split inside the limits, the answer polished;
//   4. refine (tiago_ik_refine.hpp): when nothing is feasible yet, golden-section maximisation
//      of the score of the best ranked (sample, branch) pairs finds windows narrower than a
//      step;
//   5. nearest pose: when nothing is feasible, a fixed number of DLS iterations from the
//      best candidate. An unsolved answer is kOutOfReach / kOrientationUnreachable only when
//      the closed form proves it (prove_unreachable), else kNotFound.
// Every loop has a compile-time or configured bound; there is no randomness. Each stage is
// cut into small steps that read and write only a caller-owned TiagoIkJob (tiago_ik_job.hpp),
// so that a solve can stop after any step and continue on a later call with the same bits.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/kinematics/tiago_ik_config.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_job.hpp"
#include "firmware/kinematics/tiago_ik_refine.hpp"
#include "firmware/kinematics/tiago_ik_singular.hpp"

namespace teleop::kinematics::tiago_ik_detail {

/// The search of one TIAGo arm on scalar S: its constants, and its steps over a job.
template <class S>
class Search {
  using Job = TiagoIkJob<S>;
  using Stage = typename Job::Stage;
  using Joints = std::array<S, 7>;

 public:
  /// Work units of the steps (TiagoArmIk::kElbowUnits, where they are described).
  static constexpr int kElbowUnits = 1;
  static constexpr int kHalfUnits = 2;
  static constexpr int kDlsIterationUnits = 3;

  /// `spec`: the arm as make_arm in firmware/robots builds it (either side).
  Search(const ArmSpec& spec, const TiagoIkConfig& config, const IkTolerance<S>& tolerance) noexcept
      : chain_(spec), geo_(make_geometry(chain_)), config_(config), tol_(tolerance) {
    // The coarse-to-fine order needs a power of two; round down, within [2, kMaxGrid].
    int n = 2;
    while (n * 2 <= config_.scan_intervals && n * 2 <= kMaxGrid) {
      n *= 2;
    }
    config_.scan_intervals = n;
    band_ = math::from_double<S>(config_.limit_band_rad);
    warm_jump_ = math::from_double<S>(config_.warm_jump_rad);
    local_step_ = math::from_double<S>(config_.local_step_rad);
    golden_ratio_ = math::from_double<S>(0.61803398874989485);
    pull_tolerance_ =
        local_step_ /
        math::from_double<S>(static_cast<double>(1 << math::clamp(config_.bisection_steps, 0, 30)));
    tenth_ = math::from_double<S>(0.1);
    pull_window_ = math::max(pull_tolerance_, S(band_ / S(8)));
    pull_aim_ = pull_window_ / S(2);
    geo_.slack = tol_.orientation_rad * math::from_double<S>(config_.slack_fraction);
    geo_.shoulder_slack = geo_.slack * geo_.slack;
    dls_ = DlsConfig<S>{config_.dls_iterations, math::from_double<S>(0.02),
                        math::from_double<S>(0.1), math::from_double<S>(0.2)};
    polish_ = DlsConfig<S>{config_.polish_iterations, math::from_double<S>(1e-3),
                           math::from_double<S>(0.1), math::from_double<S>(0.05)};
    singular_sin2_ = math::square(math::from_double<S>(config_.singular_sin));
    polish_window_ = math::from_double<S>(config_.polish_window_rad);
  }

  const ChainKinematics<S, 7>& chain() const noexcept { return chain_; }
  const Geometry<S>& geometry() const noexcept { return geo_; }
  const IkTolerance<S>& tolerance() const noexcept { return tol_; }

  /// The work units (see kElbowUnits) of the job's next step: estimates, a half sample's 2
  /// units an average (it completes 0 to 4 branches, sharing their elbow and shoulder).
  int step_units(const Job& j) const noexcept {
    switch (j.stage_) {
      case Stage::kLocal:
        return 1 + config_.bisection_steps;
      case Stage::kBestAt:
      case Stage::kScan:
      case Stage::kRank:
        return j.sample_.next == 0 ? kElbowUnits : kHalfUnits;
      case Stage::kGolden:
      case Stage::kSingular:
        return j.golden_.step < 0 ? 2 : 1;
      case Stage::kNearest:
      case Stage::kPolish:
        return kDlsIterationUnits;
      case Stage::kIdle:
      case Stage::kWarm:
      case Stage::kDone:
        break;
    }
    return 1;
  }

  /// One step of the job's stage; it may hand the job on to the next stage.
  void step(Job& j) const noexcept {
    switch (j.stage_) {
      case Stage::kWarm:
        return warm_step(j);
      case Stage::kBestAt:
        return best_at_step(j);
      case Stage::kLocal:
        return local_step(j);
      case Stage::kScan:
        return scan_step(j);
      case Stage::kRank:
        return Refine<S>::rank_step(*this, j);
      case Stage::kGolden:
        return Refine<S>::golden_step(*this, j);
      case Stage::kSingular:
      case Stage::kPolish:
        // Compiled out in fixed point (the M3's flash): there neither stage is entered.
        if constexpr (kFullSearch) {
          return j.stage_ == Stage::kSingular ? Singular<S>::step(*this, j)
                                              : Singular<S>::polish_step(*this, j);
        }
        break;
      case Stage::kNearest:
        return nearest_step(j);
      case Stage::kIdle:
      case Stage::kDone:
        break;
    }
  }

 private:
  // TiagoArmIk::conclude ends a search with warm_step, finish and settle; Refine is stage 4.
  friend class ::teleop::kinematics::TiagoArmIk<S>;
  friend struct Refine<S>;
  friend struct Singular<S>;

  static constexpr int kMaxGrid = 128;  ///< largest scan_intervals the grid indices hold
  /// float and double: the elbow intervals, stage 3b, the polishes and the full ranking are
  /// compiled in (their configuration turns them on). Fixed point (the microcontroller)
  /// leaves them out: they would cost about 17 KB of the M3's flash, for a search its work
  /// budget cuts short anyway.
  static constexpr bool kFullSearch = !math::ScalarTraits<S>::kIsFixedPoint;

  /// q1 at grid index k of 0..scan_intervals (of the job's grid, tiago_ik_q1_grid.hpp).
  S grid_q1(const Job& j, int k) const noexcept {
    return tiago_ik_detail::grid_q1(j.grid_, k, config_.scan_intervals);
  }

  // ---- Stage steps. Each is one slice-able step of the search; together they are the
  // ---- search the file comment describes, in that order.

  /// 1. Warm: the branch q_prev is on, at q_prev's q1 (one branch's work). q1 stays where
  ///    it is until a limit or the reach boundary comes within limit_band_rad: a target
  ///    that moved along a path with q1 fixed is tracked exactly, a still one keeps the arm
  ///    still, and the other joints take the motion. (q1 is not stepped toward least joint
  ///    motion: that drifts q1, and paths through the wrist singularity then pass near it
  ///    instead of through it.)
  [[gnu::noinline]] void warm_step(Job& j) const noexcept {
    j.spent_ = 1;
    j.warm_ = solve_nearest(geo_, j.target_, j.seed_[0], j.seed_);
    j.tracking_ = max_step(j.warm_.q, j.seed_) <= warm_jump_;
    if (j.warm_.feasible() && j.tracking_ && !(j.warm_.score() < band_)) {
      return finish(j, j.warm_.q);
    }
    // Out of the elbow's reach for every q1 (closed form): straight to the nearest pose.
    const ElbowReach<S> reach = elbow_reach(geo_, j.target_.wrist);
    j.elbow_ = reach;
    if (!reach.reachable) {
      if (j.tracking_) {
        return begin_nearest(j, j.warm_);
      }
      begin_sample(j, reach.best_q1);
      j.stage_ = Stage::kBestAt;
      return;
    }
    j.found_ = Candidate<S>{};
    j.best_any_ = j.warm_;
    if (!j.tracking_) {
      return begin_scan(j);
    }
    j.k_ = 1;
    j.side_ = 0;
    j.have_ = false;
    j.stage_ = Stage::kLocal;
    if (config_.local_steps < 1) {
      end_local(j);
    }
  }

  /// The complete candidate of best score among the 8 branches at the elbow's best q1 (the
  /// nearest pose's start when the target is out of the elbow's reach): one sample.
  void best_at_step(Job& j) const noexcept {
    if (!sample_step(j)) {
      return;
    }
    Candidate<S> best = solve_branch(geo_, j.target_, j.sample_.q1, std::uint8_t{0}, j.seed_);
    for (const Candidate<S>& c : j.sample_.all) {
      if (c.complete && c.score() > best.score()) {
        best = c;
      }
    }
    begin_nearest(j, best);
  }

  /// 2. Local: the same branch with q1 stepped outward from q_prev[0] (the target moved a
  ///    little and a joint limit or the reach boundary came within `limit_band_rad` of
  ///    score); the first qualifying step is pulled back toward q_prev[0] by bisection,
  ///    keeping min(band, its score). Near a limit q1 so follows the band's edge every tick
  ///    instead of sticking and slipping (a stick-slip q1 makes the other joints alternate).
  ///    Both sides at each k: when both qualify, the pulled answer nearest q_prev wins
  ///    (taking the first side would let q1 zig-zag between the two band edges). One step:
  ///    one side of one k.
  void local_step(Job& j) const noexcept {
    const S sign = j.side_ == 0 ? S(1) : S(-1);
    const S from = j.seed_[0] + sign * local_step_ * S(j.k_ - 1);
    const S q1 = j.seed_[0] + sign * local_step_ * S(j.k_);
    bool other_side = true;
    if (!(q1 > geo_.hi[0] || q1 < geo_.lo[0])) {
      const Candidate<S> c = solve_branch(geo_, j.target_, q1, j.warm_.branch, j.seed_);
      ++j.spent_;
      // The first step up qualifies and the score, linear in q1 over a step (one limit
      // active), falls the other way below the band: the step down cannot qualify.
      other_side = !(j.k_ == 1 && j.side_ == 0 && j.warm_.feasible() &&
                     S(j.warm_.score() + j.warm_.score() - c.score()) < band_);
      if (c.feasible() && max_step(c.q, j.seed_) <= warm_jump_ &&
          (!(c.score() < band_) || !j.warm_.feasible())) {
        const Candidate<S> p = pull_toward(j, c, from, j.warm_.score(), j.k_ == 1);
        const S d = distance2(p.q, j.seed_);
        if (!j.have_ || d < j.best_d_) {
          j.found_ = p;
          j.best_d_ = d;
          j.have_ = true;
        }
      }
    }
    if (j.side_ == 0 && (other_side || !j.have_)) {
      j.side_ = 1;
      return;
    }
    j.side_ = 0;
    if (j.have_) {
      return finish(j, j.found_.q);
    }
    if (++j.k_ > config_.local_steps) {
      end_local(j);
    }
  }

  /// No step of q1 qualified.
  void end_local(Job& j) const noexcept {
    if (j.warm_.feasible()) {
      return finish(j, j.warm_.q);  // inside the band, but no step does better
    }
    begin_scan(j);
  }

  /// 3. Global scan, coarse to fine over q1's whole range (bit-reversed order, q_prev[0]
  ///    first). Cold: the nearest feasible branch of the first sample that has one. Warm
  ///    (tracking, but the local search failed): every sample, and the feasible answer
  ///    nearest q_prev, so the unavoidable jump is as small as the grid (and the budget)
  ///    allows. One step: a sample's elbow stage or one of its elbow solutions.
  void begin_scan(Job& j) const noexcept {
    j.have_ = false;
    j.best_d_ = S(0);
    j.sample_.all = {};
    j.stage_ = Stage::kScan;
    full_q1_grid(geo_, config_.scan_intervals, j.grid_);
    if constexpr (kFullSearch) {
      if (config_.elbow_intervals) {
        elbow_q1_grid(geo_, j.elbow_, config_.scan_intervals, j.grid_);
      }
    }
    j.k_ = -1;  // q_prev[0], then the grid (k = 0..n), then its extra points
    Singular<S>::reset(*this, j);
    next_scan_sample(j);
  }

  void next_scan_sample(Job& j) const noexcept {
    const int n = config_.scan_intervals;
    if (j.k_ > n + j.grid_.extra_count || j.spent_ >= config_.max_evaluations) {
      return end_scan(j);
    }
    begin_sample(j, j.k_ > n   ? j.grid_.extra[static_cast<std::size_t>(j.k_ - n - 1)]
                    : j.k_ < 0 ? j.seed_[0]
                               : grid_q1(j, bit_reversed(j.k_, n)));
  }

  void scan_step(Job& j) const noexcept {
    if (!sample_step(j)) {
      return;
    }
    j.spent_ += 1 + j.sample_.complete;
    for (const Candidate<S>& c : j.sample_.all) {
      if (c.score() > j.best_any_.score()) {
        j.best_any_ = c;
      }
      if (c.feasible()) {
        const S d = distance2(c.q, j.seed_);
        if (!j.have_ || d < j.best_d_) {
          j.found_ = c;
          j.best_d_ = d;
          j.have_ = true;
        }
      } else if (kFullSearch && config_.singular_candidates > 0) {
        Singular<S>::track(*this, j, c);
      }
    }
    if (j.have_ && !j.tracking_) {
      return end_scan(j);
    }
    ++j.k_;
    next_scan_sample(j);
  }

  void end_scan(Job& j) const noexcept {
    if (j.have_) {
      return finish(j, j.found_.q);
    }
    // Stage 3b (tiago_ik_singular.hpp), then stage 4 (tiago_ik_refine.hpp).
    if constexpr (kFullSearch) {
      Singular<S>::next(*this, j);
    } else {
      Refine<S>::begin(*this, j);
    }
  }

  /// 5. Nothing exact inside the limits: a fixed number of DLS iterations (joint limits
  ///    enforced throughout) from `start`, the nearest reachable pose (kOutOfReach or
  ///    kOrientationUnreachable; kSolved if it converges). One step: one iteration.
  void begin_nearest(Job& j, const Candidate<S>& start) const noexcept {
    start_point(j, start);
    j.dls_iteration_ = 0;
    j.stage_ = Stage::kNearest;
    if (dls_.iterations <= 0) {
      finish(j, j.dls_q_);
    }
  }

  /// The DLS start: `start` completed (its branch at its q1) and clamped into the limits.
  void start_point(Job& j, Candidate<S> start) const noexcept {
    if (!start.complete) {
      start = solve_branch(geo_, j.target_, start.q[0], start.branch, j.seed_);
    }
    for (std::size_t i = 0; i < 7; ++i) {
      j.dls_q_[i] = math::clamp(start.q[i], chain_.lower(i), chain_.upper(i));
    }
  }

  /// conclude's last resort: `c` as a nearest pose, without iterations.
  void settle(Job& j, const Candidate<S>& c) const noexcept {
    start_point(j, c);
    finish(j, j.dls_q_);
  }

  void nearest_step(Job& j) const noexcept {
    const bool more = dls_iteration(chain_, j.goal_, j.dls_q_, dls_, S(0), tol_);
    if (!more || ++j.dls_iteration_ >= dls_.iterations) {
      finish(j, j.dls_q_);
    }
  }

  // ---- Shared pieces.

  /// Makes q1 the current sample, none of its branches known yet.
  void begin_sample(Job& j, S q1) const noexcept {
    j.sample_.q1 = q1;
    j.sample_.next = 0;
    j.sample_.complete = 0;
  }

  /// The next step of the current sample (the elbow stage, then each elbow solution that is
  /// not cut at once); true once all 8 branches are known.
  bool sample_step(Job& j) const noexcept {
    typename Job::Sample& s = j.sample_;
    if (s.next == 0) {
      s.elbow = elbow_stage(geo_, j.target_.wrist, s.q1);
    } else {
      s.complete += solve_half(j, s.next - 1);
    }
    ++s.next;
    // Cut elbow solutions cost next to nothing: they are not a step of their own.
    while (s.next <= 2 && elbow_cut(geo_, s.elbow, half_index(s.next - 1))) {
      s.complete += solve_half(j, s.next - 1);
      ++s.next;
    }
    return s.next > 2;
  }

  static std::size_t half_index(int half) noexcept { return half == 0 ? 0U : 1U; }

  /// The current sample's elbow solution `half` (0 or 1): its 4 branches.
  int solve_half(Job& j, int half) const noexcept {
    return tiago_ik_detail::solve_half(geo_, j.target_, j.sample_.q1, j.sample_.elbow,
                                       half_index(half), j.seed_, j.sample_.all);
  }

  /// Moves a feasible answer's q1 back toward `from` (where its branch does not qualify) by
  /// false position (Illinois) on score - keep, keep = min(limit band, its score), down to
  /// the precision bisection_steps halvings of a local step would give: q1 moves no further
  /// than it must. The score is about linear in q1 over a local step (one limit is
  /// active), so one or two evaluations usually do. `from_score`: the branch's score at
  /// `from` when known (has_from), else the first step bisects.
  Candidate<S> pull_toward(Job& j, const Candidate<S>& feasible, S from, S from_score,
                           bool has_from) const noexcept {
    const S keep = math::min(band_, feasible.score());
    Candidate<S> best = feasible;
    S in = feasible.q[0];
    S out = from;
    // Aimed a little inside the band's edge, and done once within pull_window_ of it.
    S g_in = feasible.score() - keep - pull_aim_;
    S g_out = from_score - keep - pull_aim_;
    bool slope = has_from && g_out < S(0);
    int last = 0;  // the side the previous step moved: +1 in, -1 out
    for (int i = 0; i < config_.bisection_steps; ++i) {
      if (!(math::abs(in - out) > pull_tolerance_) || !(g_in + pull_aim_ > pull_window_)) {
        break;
      }
      S x = (in + out) / S(2);
      if (slope && g_in - g_out > S(0)) {
        // Kept off the ends by a tenth of the bracket so that a bad slope still shrinks it.
        const S t = math::clamp(S(g_in / (g_in - g_out)), tenth_, S(S(1) - tenth_));
        x = in + (out - in) * t;
      }
      const Candidate<S> c = solve_branch(geo_, j.target_, x, feasible.branch, j.seed_);
      ++j.spent_;
      if (c.feasible() && !(c.score() < keep)) {
        best = c;
        in = x;
        g_in = c.score() - keep - pull_aim_;
        if (last > 0) {
          g_out /= S(2);
        }
        last = 1;
      } else {
        out = x;
        g_out = c.score() - keep - pull_aim_;
        slope = slope || g_out < S(0);
        if (last < 0) {
          g_in /= S(2);
        }
        last = -1;
      }
    }
    return best;
  }

  /// The answer: `q` with its pose errors against the goal, and the status they give.
  [[gnu::noinline]] void finish(Job& j, const Joints& q) const noexcept {
    IkResult<S, 7>& r = j.result_;
    r.q = q;
    pose_error(chain_, q, j.goal_, r.position_error_m, r.orientation_error_rad);
    r.status = classify(r.position_error_m, r.orientation_error_rad, tol_);
    if (r.status != IkStatus::kSolved) {
      // Unreachable only when the closed form proves it (a search that gave up proves nothing).
      const Unreachable proof = prove_unreachable(geo_, j.target_, j.goal_.translation);
      if (proof == Unreachable::kUnproven ||
          (r.status == IkStatus::kOutOfReach && proof != Unreachable::kPosition)) {
        r.status = IkStatus::kNotFound;
      }
    }
    j.stage_ = Stage::kDone;
  }

  /// Grid index of scan sample k of 0..n, coarse to fine: n/2, n/4, 3n/4, n/8, ... (bit
  /// reversal of k; n is a power of two), then n (the upper limit) last. Integers only.
  static int bit_reversed(int k, int n) noexcept {
    if (k >= n) {
      return n;
    }
    unsigned r = 0;
    unsigned rest = static_cast<unsigned>(k);
    for (int m = n >> 1; m > 0; m >>= 1) {
      r = (r << 1U) | (rest & 1U);
      rest >>= 1U;
    }
    return static_cast<int>(r);
  }

  ChainKinematics<S, 7> chain_;
  Geometry<S> geo_;
  TiagoIkConfig config_;
  IkTolerance<S> tol_;
  S band_{};
  S warm_jump_{};
  S local_step_{};
  S golden_ratio_{};
  S pull_tolerance_{};  ///< the pull's precision: a local step halved bisection_steps times
  S tenth_{};
  S pull_window_{};  ///< a pulled answer's score within this above the band's edge is taken
  S pull_aim_{};     ///< the false position aims this far above the edge
  DlsConfig<S> dls_{};
  DlsConfig<S> polish_{};  ///< the singular stage's polish: light damping, small steps
  S singular_sin2_{};
  S polish_window_{};
};

}  // namespace teleop::kinematics::tiago_ik_detail
