#pragma once
// Analytic IK of the TIAGo arm (family R-2R-R-3R; derivation in docs/ik_tiago.md).
// q1 is the free parameter: for a fixed q1 the other six joints have a closed form with up
// to 8 branches (tiago_ik_detail.hpp). The redundancy is resolved by a bounded,
// deterministic 1-D search over q1 that starts at the previous q1:
//   1. warm: the branch q_prev is on, at q1 = q_prev[0] (one branch's work);
//   2. local: that branch at q1 = q_prev[0] +- k * 0.015 rad, k = 1..8; the first feasible
//      step is bisected back toward q_prev[0] (q1 moves no more than it must);
//   3. scan: 129 q1 samples over the whole range in coarse-to-fine (bit-reversed) order, all
//      8 branches each (a subtree is cut as soon as its elbow or shoulder fails); cold: the
//      nearest feasible branch of the first sample that has one; warm: the feasible answer
//      nearest q_prev over all samples;
//   4. refine: when no sample is feasible, golden-section maximisation of the score of the
//      best local maxima (per branch, along the grid) finds windows narrower than a step;
//   5. nearest pose: when nothing is feasible, a fixed number of DLS iterations from the
//      best candidate (kOutOfReach or kOrientationUnreachable).
// Every loop has a compile-time or configured bound; there is no randomness. The search is
// a sequence of small steps over a caller-owned TiagoIkJob (tiago_ik_job.hpp), so that it can
// be cut into slices (start / resume / has_answer / conclude) for a tick's work budget.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/detail/ik_input.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/kinematics/tiago_ik_config.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_job.hpp"

namespace teleop::kinematics {

/// Analytic IK of one TIAGo arm on scalar S (see the file comment).
template <class S>
class TiagoArmIk {
  using Stage = typename TiagoIkJob<S>::Stage;

 public:
  using Joints = std::array<S, 7>;
  using Job = TiagoIkJob<S>;

  /// Work units of the steps resume() cuts a solve into (one unit: one branch evaluation,
  /// about 13k instructions in Q16.16 on a Cortex-M3; docs/targets.md). A call always takes
  /// one step, so a budget below the largest step (these, and 1 + bisection_steps for a
  /// local step) still makes progress but may be exceeded by that step.
  static constexpr int kElbowUnits = 1;         ///< a sample's elbow stage (and its cut halves)
  static constexpr int kHalfUnits = 2;          ///< one elbow solution's 4 branches
  static constexpr int kDlsIterationUnits = 3;  ///< one DLS iteration (frames, Jacobian, 2 solves)

  /// `spec`: the arm as make_arm in firmware/robots builds it (either side).
  explicit TiagoArmIk(const ArmSpec& spec,
                      const TiagoIkConfig& config = default_tiago_ik_config<S>(),
                      const IkTolerance<S>& tolerance = default_ik_tolerance<S>()) noexcept
      : chain_(spec),
        geo_(tiago_ik_detail::make_geometry(chain_)),
        config_(config),
        tol_(tolerance) {
    // The coarse-to-fine order needs a power of two; round down, within [2, kMaxGrid].
    int n = 2;
    while (n * 2 <= config_.scan_intervals && n * 2 <= kMaxGrid) {
      n *= 2;
    }
    config_.scan_intervals = n;
    step_ = (geo_.hi[0] - geo_.lo[0]) / math::from_double<S>(config_.scan_intervals);
    band_ = math::from_double<S>(config_.limit_band_rad);
    warm_jump_ = math::from_double<S>(config_.warm_jump_rad);
    local_step_ = math::from_double<S>(config_.local_step_rad);
    golden_ratio_ = math::from_double<S>(0.61803398874989485);
    dls_ = DlsConfig<S>{config_.dls_iterations, math::from_double<S>(0.02),
                        math::from_double<S>(0.1), math::from_double<S>(0.2)};
  }

  /// target: grasping-point pose in the chain base (torso link) frame, the frame
  /// chain().fk() answers in, checked as every solver checks it (detail/ik_input.hpp) and
  /// solved with its rotation re-orthonormalised. q_prev: previous joints (warm) or a
  /// mid-range seed (cold); non-finite entries are replaced by mid-range. Bounded work; the
  /// joints returned are inside the soft limits always. The whole solve in one call: start + resume
  /// unbounded.
  IkResult<S, 7> solve(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    Job job;
    start(target, q_prev, job);
    resume(job, 0);
    return job.result();
  }

  /// Starts a solve (see solve) in `job`, replacing any solve in progress. Checks and
  /// prepares the target only: no branch is evaluated until resume.
  void start(const math::Pose<S>& target, const Joints& q_prev, Job& job) const noexcept {
    job.seed_ = detail::sanitize_seed(chain_, q_prev);
    if (!detail::valid_target(target)) {
      job.result_ = detail::invalid_input_result(job.seed_);
      job.stage_ = Job::Stage::kDone;
      return;
    }
    job.goal_ = detail::orthonormalised(target);
    job.target_ = tiago_ik_detail::wrist_target(geo_, job.goal_);
    job.spent_ = 0;
    job.stage_ = Job::Stage::kWarm;
  }

  /// Continues `job` for about `budget` work units (0: to the end). True when the answer is
  /// ready in job.result() (the job is then idle for the next start); false when the budget
  /// ran out first: call again (a later tick) to continue exactly where it stopped, or
  /// conclude() to end it now.
  bool resume(Job& job, int budget) const noexcept {
    int used = 0;
    while (job.stage_ != Stage::kIdle && job.stage_ != Stage::kDone) {
      // A step starts when the budget allows it, and always as the call's first step.
      const int units = step_units(job);
      if (budget > 0 && used > 0 && used + units > budget) {
        return false;
      }
      used += units;
      step(job);
    }
    const bool done = job.stage_ == Stage::kDone;
    job.stage_ = Stage::kIdle;
    return done;
  }

  /// conclude(job) would answer with joints that solve the target inside the limits (an
  /// answer found, or the warm one), or with an iterate of the nearest pose's DLS (each a
  /// nearest pose of its own): stopping now loses only optimality. False while the search
  /// has nothing usable yet.
  bool has_answer(const Job& job) const noexcept {
    switch (job.stage_) {
      case Stage::kLocal:
        return job.have_ || job.warm_.feasible();
      case Stage::kScan:
        return job.have_;
      case Stage::kNearest:
      case Stage::kDone:
        return true;
      case Stage::kIdle:
      case Stage::kWarm:
      case Stage::kBestAt:
      case Stage::kRank:
      case Stage::kGolden:
        break;
    }
    return false;
  }

  /// Ends `job` now with the best answer its search has so far, for a caller that cannot
  /// wait for the rest (a tick's budget ran out): the nearest qualifying answer found, else
  /// the warm answer when it is exact (inside the limit band), else the best candidate as
  /// a nearest pose without DLS iterations. At most one more branch evaluation. The answer
  /// is in job.result(); the job is idle.
  void conclude(Job& job) const noexcept {
    if (job.stage_ == Stage::kWarm) {
      warm_step(job);
    }
    switch (job.stage_) {
      case Stage::kLocal:
        if (job.have_) {
          finish(job, job.found_.q);
        } else if (job.warm_.feasible()) {
          finish(job, job.warm_.q);
        } else {
          settle(job, job.best_any_);
        }
        break;
      case Stage::kScan:
        if (job.have_) {
          finish(job, job.found_.q);
        } else {
          settle(job, job.best_any_);
        }
        break;
      case Stage::kBestAt:
        settle(job, job.warm_);
        break;
      case Stage::kRank:
        settle(job, job.best_any_);
        break;
      case Stage::kGolden:
        settle(job, job.golden_.step >= 0 && job.golden_.best.score() > job.best_any_.score()
                        ? job.golden_.best
                        : job.best_any_);
        break;
      case Stage::kNearest:
        finish(job, job.dls_q_);
        break;
      case Stage::kWarm:
      case Stage::kIdle:
      case Stage::kDone:
        break;
    }
    job.stage_ = Stage::kIdle;
  }

  /// Forward kinematics of the arm this solver inverts.
  const ChainKinematics<S, 7>& chain() const noexcept { return chain_; }

  /// What kSolved means here.
  const IkTolerance<S>& tolerance() const noexcept { return tol_; }

  /// The middle of every joint's soft range: the cold-start seed.
  Joints mid_range() const noexcept {
    Joints q{};
    for (std::size_t i = 0; i < 7; ++i) {
      q[i] = (geo_.lo[i] + geo_.hi[i]) / S(2);
    }
    return q;
  }

 private:
  using Candidate = tiago_ik_detail::Candidate<S>;

  static constexpr int kMaxGrid = 128;  ///< largest scan_intervals the grid indices hold

  S grid_q1(int k) const noexcept {
    return k >= config_.scan_intervals ? geo_.hi[0] : geo_.lo[0] + step_ * S(k);
  }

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
        return j.golden_.step < 0 ? 2 : 1;
      case Stage::kNearest:
        return kDlsIterationUnits;
      case Stage::kIdle:
      case Stage::kWarm:
      case Stage::kDone:
        break;
    }
    return 1;
  }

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
        return rank_step(j);
      case Stage::kGolden:
        return golden_step(j);
      case Stage::kNearest:
        return nearest_step(j);
      case Stage::kIdle:
      case Stage::kDone:
        break;
    }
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
    j.warm_ = tiago_ik_detail::solve_nearest(geo_, j.target_, j.seed_[0], j.seed_);
    j.tracking_ = max_step(j.warm_.q, j.seed_) <= warm_jump_;
    if (j.warm_.feasible() && j.tracking_ && !(j.warm_.score() < band_)) {
      return finish(j, j.warm_.q);
    }
    // Out of the elbow's reach for every q1 (closed form): straight to the nearest pose.
    const tiago_ik_detail::ElbowReach<S> reach =
        tiago_ik_detail::elbow_reach(geo_, j.target_.wrist);
    if (!reach.reachable) {
      if (j.tracking_) {
        return begin_nearest(j, j.warm_);
      }
      begin_sample(j, reach.best_q1);
      j.stage_ = Stage::kBestAt;
      return;
    }
    j.found_ = Candidate{};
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
    Candidate best =
        tiago_ik_detail::solve_branch(geo_, j.target_, j.sample_.q1, std::uint8_t{0}, j.seed_);
    for (const Candidate& c : j.sample_.all) {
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
    if (!(q1 > geo_.hi[0] || q1 < geo_.lo[0])) {
      const Candidate c =
          tiago_ik_detail::solve_branch(geo_, j.target_, q1, j.warm_.branch, j.seed_);
      ++j.spent_;
      if (c.feasible() && max_step(c.q, j.seed_) <= warm_jump_ &&
          (!(c.score() < band_) || !j.warm_.feasible())) {
        const Candidate p = pull_toward(j, c, from);
        const S d = tiago_ik_detail::distance2(p.q, j.seed_);
        if (!j.have_ || d < j.best_d_) {
          j.found_ = p;
          j.best_d_ = d;
          j.have_ = true;
        }
      }
    }
    if (j.side_ == 0) {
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
    j.k_ = -1;
    j.stage_ = Stage::kScan;
    next_scan_sample(j);
  }

  void next_scan_sample(Job& j) const noexcept {
    const int n = config_.scan_intervals;
    if (j.k_ > n || j.spent_ >= config_.max_evaluations) {
      return end_scan(j);
    }
    begin_sample(j, j.k_ < 0 ? j.seed_[0] : grid_q1(bit_reversed(j.k_, n)));
  }

  void scan_step(Job& j) const noexcept {
    if (!sample_step(j)) {
      return;
    }
    j.spent_ += 1 + j.sample_.complete;
    for (const Candidate& c : j.sample_.all) {
      if (c.score() > j.best_any_.score()) {
        j.best_any_ = c;
      }
      if (c.feasible()) {
        const S d = tiago_ik_detail::distance2(c.q, j.seed_);
        if (!j.have_ || d < j.best_d_) {
          j.found_ = c;
          j.best_d_ = d;
          j.have_ = true;
        }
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
    // 4. Windows narrower than the grid step: each branch's local maxima of the score along
    //    the grid, best first, are refined by golden-section search on their two intervals.
    //    The grid is walked again in natural order with a three-sample window (no table of
    //    every sample's scores); a budget cut leaves the maxima found so far.
    j.ranked_ = typename Job::Ranked{};
    j.window_ = {};
    j.sample_.all = {};
    j.k_ = 0;
    j.stage_ = Stage::kRank;
    next_rank_sample(j);
  }

  /// Stage 4's ranking: sample k is evaluated (unless k = n + 1), then sample k - 1, whose
  /// neighbours are now known, offers its local maxima. Steps as in the scan.
  void next_rank_sample(Job& j) const noexcept {
    const int n = config_.scan_intervals;
    while (j.k_ <= n + 1) {
      if (j.k_ <= n) {
        if (j.spent_ >= config_.max_evaluations) {
          break;
        }
        begin_sample(j, grid_q1(j.k_));
        return;
      }
      offer_maxima(j);  // k = n + 1: the last sample, no evaluation
    }
    begin_golden(j);
  }

  void rank_step(Job& j) const noexcept {
    if (!sample_step(j)) {
      return;
    }
    j.spent_ += 1 + j.sample_.complete;
    offer_maxima(j);
    next_rank_sample(j);
  }

  /// Sample k - 1 offers the branches whose score is a local maximum along the grid; the
  /// window moves on by one sample.
  void offer_maxima(Job& j) const noexcept {
    const int n = config_.scan_intervals;
    const int m = j.k_ - 1;  // the sample whose neighbours are now known
    const auto& all = j.sample_.all;
    for (std::uint8_t b = 0; m >= 0 && b < tiago_ik_detail::kBranches; ++b) {
      const S sc = j.window_[1][b];
      const bool left_ok = m == 0 || !(j.window_[0][b] > sc);
      const bool right_ok = m == n || !(all[b].score() > sc);
      if (left_ok && right_ok) {
        j.ranked_.offer(sc, static_cast<std::uint8_t>(m), b);
      }
    }
    j.window_[0] = j.window_[1];
    for (std::uint8_t b = 0; b < tiago_ik_detail::kBranches; ++b) {
      j.window_[1][b] = all[b].score();
    }
    ++j.k_;
  }

  void begin_golden(Job& j) const noexcept {
    const auto limit = static_cast<std::size_t>(config_.golden_candidates);
    j.refine_count_ = j.ranked_.count < limit ? j.ranked_.count : limit;
    j.refine_ = 0;
    j.golden_.step = -1;
    j.stage_ = Stage::kGolden;
    if (!(j.refine_ < j.refine_count_ && j.spent_ < config_.max_evaluations)) {
      begin_nearest(j, j.best_any_);
    }
  }

  /// Golden-section maximisation of one branch's score over a ranked sample's
  /// neighbourhood; stops at the first feasible point. One step: the bracket (two
  /// evaluations), then one evaluation per section.
  void golden_step(Job& j) const noexcept {
    typename Job::Golden& g = j.golden_;
    const S ratio = golden_ratio_;
    if (g.step < 0) {
      const S around = grid_q1(j.ranked_.sample[j.refine_]);
      g.branch = j.ranked_.branch[j.refine_];
      g.a = math::max(geo_.lo[0], around - step_);
      g.b = math::min(geo_.hi[0], around + step_);
      g.x1 = g.b - ratio * (g.b - g.a);
      g.x2 = g.a + ratio * (g.b - g.a);
      g.c1 = tiago_ik_detail::solve_branch(geo_, j.target_, g.x1, g.branch, j.seed_);
      g.c2 = tiago_ik_detail::solve_branch(geo_, j.target_, g.x2, g.branch, j.seed_);
      g.best = g.c1.score() > g.c2.score() ? g.c1 : g.c2;
      j.spent_ += 2;
      g.step = 0;
    } else {
      if (g.c1.score() > g.c2.score()) {
        g.b = g.x2;
        g.x2 = g.x1;
        g.c2 = g.c1;
        g.x1 = g.b - ratio * (g.b - g.a);
        g.c1 = tiago_ik_detail::solve_branch(geo_, j.target_, g.x1, g.branch, j.seed_);
      } else {
        g.a = g.x1;
        g.x1 = g.x2;
        g.c1 = g.c2;
        g.x2 = g.a + ratio * (g.b - g.a);
        g.c2 = tiago_ik_detail::solve_branch(geo_, j.target_, g.x2, g.branch, j.seed_);
      }
      ++g.step;
      ++j.spent_;
    }
    // The loop test of the next section (or the end of this pair).
    if (g.step < config_.golden_steps && j.spent_ < config_.max_evaluations) {
      for (const Candidate* c : {&g.c1, &g.c2}) {
        if (c->score() > g.best.score()) {
          g.best = *c;
        }
      }
      if (!g.best.feasible()) {
        return;  // the next section
      }
    }
    if (g.best.feasible()) {
      return finish(j, g.best.q);
    }
    if (g.best.score() > j.best_any_.score()) {
      j.best_any_ = g.best;
    }
    g.step = -1;
    ++j.refine_;
    if (!(j.refine_ < j.refine_count_ && j.spent_ < config_.max_evaluations)) {
      begin_nearest(j, j.best_any_);
    }
  }

  /// 5. Nothing exact inside the limits: a fixed number of DLS iterations (joint limits
  ///    enforced throughout) from `start`, the nearest reachable pose (kOutOfReach or
  ///    kOrientationUnreachable; kSolved if it converges). One step: one iteration.
  void begin_nearest(Job& j, const Candidate& start) const noexcept {
    start_point(j, start);
    j.dls_iteration_ = 0;
    j.stage_ = Stage::kNearest;
    if (dls_.iterations <= 0) {
      finish(j, j.dls_q_);
    }
  }

  /// The DLS start: `start` completed (its branch at its q1) and clamped into the limits.
  void start_point(Job& j, Candidate start) const noexcept {
    if (!start.complete) {
      start = tiago_ik_detail::solve_branch(geo_, j.target_, start.q[0], start.branch, j.seed_);
    }
    for (std::size_t i = 0; i < 7; ++i) {
      j.dls_q_[i] = math::clamp(start.q[i], chain_.lower(i), chain_.upper(i));
    }
  }

  /// conclude's last resort: `c` as a nearest pose, without iterations.
  void settle(Job& j, const Candidate& c) const noexcept {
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
      s.elbow = tiago_ik_detail::elbow_stage(geo_, j.target_.wrist, s.q1);
    } else {
      s.complete += solve_half(j, s.next - 1);
    }
    ++s.next;
    // Cut elbow solutions cost next to nothing: they are not a step of their own.
    while (s.next <= 2 && tiago_ik_detail::elbow_cut(geo_, s.elbow, half_index(s.next - 1))) {
      s.complete += solve_half(j, s.next - 1);
      ++s.next;
    }
    return s.next > 2;
  }

  static std::size_t half_index(int half) noexcept { return half == 0 ? 0U : 1U; }

  int solve_half(Job& j, int half) const noexcept {
    return tiago_ik_detail::solve_half(geo_, j.target_, j.sample_.q1, j.sample_.elbow,
                                       half_index(half), j.seed_, j.sample_.all);
  }

  /// Moves a feasible answer's q1 back toward `from` (infeasible for its branch) by bisection,
  /// keeping a score of min(limit band, its score): q1 moves no further than it must.
  Candidate pull_toward(Job& j, const Candidate& feasible, S from) const noexcept {
    const S keep = math::min(band_, feasible.score());
    Candidate best = feasible;
    S in = feasible.q[0];
    S out = from;
    for (int i = 0; i < config_.bisection_steps; ++i) {
      const S mid = (in + out) / S(2);
      const Candidate c =
          tiago_ik_detail::solve_branch(geo_, j.target_, mid, feasible.branch, j.seed_);
      ++j.spent_;
      if (c.feasible() && !(c.score() < keep)) {
        best = c;
        in = mid;
      } else {
        out = mid;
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

  static S max_step(const Joints& a, const Joints& b) noexcept {
    S m = S(0);
    for (std::size_t i = 0; i < 7; ++i) {
      m = math::max(m, math::abs(a[i] - b[i]));
    }
    return m;
  }

  ChainKinematics<S, 7> chain_;
  tiago_ik_detail::Geometry<S> geo_;
  TiagoIkConfig config_;
  IkTolerance<S> tol_;
  S step_{};
  S band_{};
  S warm_jump_{};
  S local_step_{};
  S golden_ratio_{};
  DlsConfig<S> dls_{};
};

/// TiagoArmIk with the microcontroller configuration (kTiagoMcuIkConfig).
template <class S>
class TiagoMcuArmIk : public TiagoArmIk<S> {
 public:
  explicit TiagoMcuArmIk(const ArmSpec& spec) noexcept : TiagoArmIk<S>(spec, kTiagoMcuIkConfig) {}
};

}  // namespace teleop::kinematics
