#pragma once
// Analytic IK of the TIAGo arm (family R-2R-R-3R; issue 2, derivation in docs/ik_tiago.md).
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
// Every loop has a compile-time or configured bound; there is no randomness.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::kinematics {

/// The fixed bounds of the q1 search. The defaults reach the figures. Worst case:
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
  double max_rotation_error = 1e-3;  ///< |R^T R - I| entries above this: kInvalidInput
  /// Per-solve budget of branch evaluations for stages 3 and 4 (a scan sample costs 1 plus
  /// its complete branches; stages 1-2 count too). When it runs out the search stops with
  /// what it has (the nearest feasible answer so far, else stage 5 from the best candidate).
  /// The default never binds (the worst case is about 2,500); see default_tiago_ik_config.
  int max_evaluations = 4096;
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
  }
  return c;
}

/// Tolerances for kSolved on scalar S: 1e-9 in double, about 1e-4 in float.
template <class S>
IkTolerance<S> default_ik_tolerance() noexcept {
  const double e = 800.0 * math::ScalarTraits<S>::kEpsilon;
  const double t = e > 1e-9 ? e : 1e-9;
  return IkTolerance<S>{math::from_double<S>(t), math::from_double<S>(t)};
}

/// Analytic IK of one TIAGo arm on scalar S (see the file comment).
template <class S>
class TiagoArmIk {
 public:
  using Joints = std::array<S, 7>;

  /// `spec`: the arm as robots::make_arm builds it (either side).
  explicit TiagoArmIk(const robots::ArmSpec& spec,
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
    range_ = geo_.hi[0] - geo_.lo[0];
    step_ = range_ / math::from_double<S>(config_.scan_intervals);
    band_ = math::from_double<S>(config_.limit_band_rad);
    warm_jump_ = math::from_double<S>(config_.warm_jump_rad);
    local_step_ = math::from_double<S>(config_.local_step_rad);
    rotation_tol_ = math::from_double<S>(config_.max_rotation_error);
    golden_ratio_ = math::from_double<S>(0.61803398874989485);
    dls_ = DlsConfig<S>{config_.dls_iterations, math::from_double<S>(0.02),
                        math::from_double<S>(0.1), math::from_double<S>(0.2)};
  }

  /// target: grasping-point pose in the chain base (torso link) frame, the frame
  /// chain().fk() answers in. q_prev: previous joints (warm) or a mid-range seed (cold);
  /// non-finite entries are replaced by mid-range. Bounded work; the joints returned are
  /// inside the soft limits always.
  IkResult<S, 7> solve(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    const Joints seed = sanitized(q_prev);
    math::Pose<S> goal;
    if (!valid_target(target, goal)) {
      IkResult<S, 7> r;
      r.q = seed;
      r.status = IkStatus::kInvalidInput;
      return r;
    }
    const tiago_ik_detail::WristTarget<S> t = tiago_ik_detail::wrist_target(geo_, goal);

    // 1. Warm: the branch q_prev is on, at q_prev's q1 (one branch's work). q1 stays where
    //    it is until a limit or the reach boundary comes within limit_band_rad: a target
    //    that moved along a path with q1 fixed is tracked exactly, a still one keeps the arm
    //    still, and the other joints take the motion.
    //    (A minimum-joint-motion step on q1 was tried: 1.5 us more per tick, and it drifts
    //    q1 so that paths through the wrist singularity pass near it instead of through it.)
    int spent = 1;  // branch evaluations so far (config_.max_evaluations bounds stages 3-4)
    const Candidate warm = tiago_ik_detail::solve_nearest(geo_, t, seed[0], seed);
    const bool tracking = max_step(warm.q, seed) <= warm_jump_;
    if (warm.feasible() && tracking && !(warm.score() < band_)) {
      return finish(warm.q, goal);
    }

    // Out of the elbow's reach for every q1 (closed form): straight to the nearest pose.
    const tiago_ik_detail::ElbowReach<S> reach = tiago_ik_detail::elbow_reach(geo_, t.wrist);
    if (!reach.reachable) {
      return nearest_pose(t, goal, seed, tracking ? warm : best_at(t, reach.best_q1, seed));
    }

    // 2. Local: the same branch with q1 stepped outward from q_prev[0] (the target moved a
    //    little and a joint limit or the reach boundary came within `limit_band_rad` of
    //    score); the first qualifying step is pulled back toward q_prev[0] by bisection,
    //    keeping min(band, its score). Near a limit q1 so follows the band's edge
    //    every tick instead of sticking and slipping (a stick-slip q1 made the other joints
    //    alternate).
    Candidate found{};
    if (tracking) {
      if (local_search(t, seed, warm, spent, found)) {
        return finish(found.q, goal);
      }
      if (warm.feasible()) {
        return finish(warm.q, goal);  // inside the band, but no step does better
      }
    }

    // 3-4. Global scan and refinement (out of line: their tables are not on the stack
    //      while stage 5's DLS runs).
    Candidate best_any = warm;
    if (search(t, seed, tracking, spent, best_any, found)) {
      return finish(found.q, goal);
    }

    // 5. Nothing exact inside the limits: the nearest reachable pose.
    return nearest_pose(t, goal, seed, best_any);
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

  static constexpr int kMaxGrid = 128;  ///< largest scan_intervals the score table holds

  /// The best few (score, q1, branch) local maxima, sorted by score, for stage 4.
  struct Ranked {
    static constexpr std::size_t kCapacity = 16;
    std::array<S, kCapacity> score{};
    std::array<std::uint8_t, kCapacity> sample{};  ///< grid index (scan_intervals <= 128)
    std::array<std::uint8_t, kCapacity> branch{};
    std::size_t count = 0;
    void offer(S sc, std::uint8_t at, std::uint8_t b) noexcept {
      std::size_t i = count;
      if (count == kCapacity) {
        i = kCapacity - 1;
        if (!(sc > score[i])) {
          return;
        }
      } else {
        ++count;
      }
      score[i] = sc;
      sample[i] = at;
      branch[i] = b;
      for (; i > 0 && score[i] > score[i - 1]; --i) {
        const S ts = score[i];
        score[i] = score[i - 1];
        score[i - 1] = ts;
        const std::uint8_t tq = sample[i];
        sample[i] = sample[i - 1];
        sample[i - 1] = tq;
        const std::uint8_t tb = branch[i];
        branch[i] = branch[i - 1];
        branch[i - 1] = tb;
      }
    }
  };

  S grid_q1(int k) const noexcept {
    return k >= config_.scan_intervals ? geo_.hi[0] : geo_.lo[0] + step_ * S(k);
  }

  /// Stage 2 (see solve): true with `out` when a step of q1 qualifies. Out of line, so
  /// its candidates are not in solve's frame under stages 3-5.
  [[gnu::noinline]] bool local_search(const tiago_ik_detail::WristTarget<S>& t, const Joints& seed,
                                      const Candidate& warm, int& spent,
                                      Candidate& out) const noexcept {
    for (int k = 1; k <= config_.local_steps; ++k) {
      // Both sides at each k: when both qualify, the pulled answer nearest q_prev wins
      // (taking the first side would let q1 zig-zag between the two band edges).
      Candidate pulled{};
      bool have = false;
      S pulled_d = S(0);
      for (const S sign : {S(1), S(-1)}) {
        const S from = seed[0] + sign * local_step_ * S(k - 1);
        const S q1 = seed[0] + sign * local_step_ * S(k);
        if (q1 > geo_.hi[0] || q1 < geo_.lo[0]) {
          continue;
        }
        const Candidate c = tiago_ik_detail::solve_branch(geo_, t, q1, warm.branch, seed);
        ++spent;
        if (c.feasible() && max_step(c.q, seed) <= warm_jump_ &&
            (!(c.score() < band_) || !warm.feasible())) {
          const Candidate p = pull_toward(t, c, from, seed, spent);
          const S d = tiago_ik_detail::distance2(p.q, seed);
          if (!have || d < pulled_d) {
            pulled = p;
            pulled_d = d;
            have = true;
          }
        }
      }
      if (have) {
        out = pulled;
        return true;
      }
    }
    return false;
  }

  /// Stage 3 (see search). Out of line: its candidates are not under stage 4's.
  [[gnu::noinline]] bool scan(const tiago_ik_detail::WristTarget<S>& t, const Joints& seed,
                              bool tracking, int& spent, Candidate& best_any,
                              Candidate& found) const noexcept {
    // 3. Global scan, coarse to fine over q1's whole range (bit-reversed order, q_prev[0]
    //    first). Cold: the nearest feasible branch of the first sample that has one. Warm
    //    (tracking, but the local search failed): every sample, and the feasible answer
    //    nearest q_prev, so the unavoidable jump is as small as the grid (and the budget)
    //    allows.
    bool have_nearest = false;
    S nearest_d = S(0);
    std::array<Candidate, tiago_ik_detail::kBranches> all{};
    const int n = config_.scan_intervals;
    for (int k = -1; k <= n && spent < config_.max_evaluations; ++k) {
      const S q1 = k < 0 ? seed[0] : grid_q1(bit_reversed(k, n));
      spent += 1 + tiago_ik_detail::solve_all(geo_, t, q1, seed, all);
      for (const Candidate& c : all) {
        if (c.score() > best_any.score()) {
          best_any = c;
        }
        if (c.feasible()) {
          const S d = tiago_ik_detail::distance2(c.q, seed);
          if (!have_nearest || d < nearest_d) {
            found = c;
            nearest_d = d;
            have_nearest = true;
          }
        }
      }
      if (have_nearest && !tracking) {
        break;
      }
    }
    return have_nearest;
  }

  /// Stage 4's ranking (see search): the grid walked in natural order, every branch's
  /// local maxima of the score offered to `ranked`. Out of line, like scan.
  [[gnu::noinline]] void rank_windows(const tiago_ik_detail::WristTarget<S>& t, const Joints& seed,
                                      int& spent, Ranked& ranked) const noexcept {
    std::array<Candidate, tiago_ik_detail::kBranches> all{};
    const int n = config_.scan_intervals;
    // Sample m's neighbours: window[0] holds m - 1, window[1] m, all[] m + 1.
    using Row = std::array<S, tiago_ik_detail::kBranches>;
    std::array<Row, 2> window{};
    for (int k = 0; k <= n + 1; ++k) {
      if (k <= n) {
        if (spent >= config_.max_evaluations) {
          break;
        }
        spent += 1 + tiago_ik_detail::solve_all(geo_, t, grid_q1(k), seed, all);
      }
      const int m = k - 1;  // the sample whose neighbours are now known
      for (std::uint8_t b = 0; m >= 0 && b < tiago_ik_detail::kBranches; ++b) {
        const S sc = window[1][b];
        const bool left_ok = m == 0 || !(window[0][b] > sc);
        const bool right_ok = m == n || !(all[b].score() > sc);
        if (left_ok && right_ok) {
          ranked.offer(sc, static_cast<std::uint8_t>(m), b);
        }
      }
      window[0] = window[1];
      for (std::uint8_t b = 0; b < tiago_ik_detail::kBranches; ++b) {
        window[1][b] = all[b].score();
      }
    }
  }

  /// Stages 3 and 4 (see solve): true with `found` feasible, else `best_any` is the best
  /// candidate seen. At most config_.max_evaluations branch evaluations in all (`spent`
  /// counts them). Out of line so that its frame is not under stage 5's.
  [[gnu::noinline]] bool search(const tiago_ik_detail::WristTarget<S>& t, const Joints& seed,
                                bool tracking, int& spent, Candidate& best_any,
                                Candidate& found) const noexcept {
    if (scan(t, seed, tracking, spent, best_any, found)) {
      return true;
    }

    // 4. Windows narrower than the grid step: each branch's local maxima of the score along
    //    the grid, best first, are refined by golden-section search on their two intervals.
    //    The grid is walked again in natural order with a three-sample window (no table of
    //    every sample's scores: that was 4 KB of stack); a budget cut leaves the maxima
    //    found so far.
    Ranked ranked{};
    rank_windows(t, seed, spent, ranked);
    const std::size_t refine = ranked.count < static_cast<std::size_t>(config_.golden_candidates)
                                   ? ranked.count
                                   : static_cast<std::size_t>(config_.golden_candidates);
    for (std::size_t i = 0; i < refine && spent < config_.max_evaluations; ++i) {
      const Candidate c = golden_max(t, grid_q1(ranked.sample[i]), ranked.branch[i], seed, spent);
      if (c.feasible()) {
        found = c;
        return true;
      }
      if (c.score() > best_any.score()) {
        best_any = c;
      }
    }
    return false;
  }

  Joints sanitized(const Joints& q) const noexcept {
    Joints out{};
    for (std::size_t i = 0; i < 7; ++i) {
      out[i] = math::isfinite(q[i]) ? math::clamp(q[i], geo_.lo[i], geo_.hi[i])
                                    : (geo_.lo[i] + geo_.hi[i]) / S(2);
    }
    return out;
  }

  /// Finite, and a rotation to within max_rotation_error; `goal` gets the target with its
  /// rotation re-orthonormalised (one Gram-Schmidt pass), which is what is solved for.
  bool valid_target(const math::Pose<S>& target, math::Pose<S>& goal) const noexcept {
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
    const math::Mat3<S> e = target.rotation.transpose() * target.rotation;
    const S tol = rotation_tol_;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (math::abs(e(i, j) - (i == j ? S(1) : S(0))) > tol) {
          return false;
        }
      }
    }
    if (!(target.rotation.determinant() > S(0))) {
      return false;
    }
    const math::Vec3<S> x =
        target.rotation.col(0) / math::norm(math::Vec3<S>(target.rotation.col(0)));
    math::Vec3<S> y = target.rotation.col(1) - x * x.dot(target.rotation.col(1));
    y = y / math::norm(y);
    goal.rotation.col(0) = x;
    goal.rotation.col(1) = y;
    goal.rotation.col(2) = x.cross(y);
    goal.translation = target.translation;
    return true;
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

  /// Moves a feasible answer's q1 back toward `from` (infeasible for its branch) by bisection,
  /// keeping a score of min(limit band, its score): q1 moves no further than it must.
  Candidate pull_toward(const tiago_ik_detail::WristTarget<S>& t, const Candidate& feasible, S from,
                        const Joints& seed, int& spent) const noexcept {
    const S keep = math::min(band_, feasible.score());
    Candidate best = feasible;
    S in = feasible.q[0];
    S out = from;
    for (int i = 0; i < config_.bisection_steps; ++i) {
      const S mid = (in + out) / S(2);
      const Candidate c = tiago_ik_detail::solve_branch(geo_, t, mid, feasible.branch, seed);
      ++spent;
      if (c.feasible() && !(c.score() < keep)) {
        best = c;
        in = mid;
      } else {
        out = mid;
      }
    }
    return best;
  }

  /// Golden-section maximisation of one branch's score over the sample's neighbourhood;
  /// stops at the first feasible point.
  Candidate golden_max(const tiago_ik_detail::WristTarget<S>& t, S around, std::uint8_t branch,
                       const Joints& seed, int& spent) const noexcept {
    const S ratio = golden_ratio_;
    S a = math::max(geo_.lo[0], around - step_);
    S b = math::min(geo_.hi[0], around + step_);
    S x1 = b - ratio * (b - a);
    S x2 = a + ratio * (b - a);
    Candidate c1 = tiago_ik_detail::solve_branch(geo_, t, x1, branch, seed);
    Candidate c2 = tiago_ik_detail::solve_branch(geo_, t, x2, branch, seed);
    Candidate best = c1.score() > c2.score() ? c1 : c2;
    spent += 2;
    for (int i = 0; i < config_.golden_steps && spent < config_.max_evaluations; ++i, ++spent) {
      for (const Candidate* c : {&c1, &c2}) {
        if (c->score() > best.score()) {
          best = *c;
        }
      }
      if (best.feasible()) {
        return best;
      }
      if (c1.score() > c2.score()) {
        b = x2;
        x2 = x1;
        c2 = c1;
        x1 = b - ratio * (b - a);
        c1 = tiago_ik_detail::solve_branch(geo_, t, x1, branch, seed);
      } else {
        a = x1;
        x1 = x2;
        c1 = c2;
        x2 = a + ratio * (b - a);
        c2 = tiago_ik_detail::solve_branch(geo_, t, x2, branch, seed);
      }
    }
    return best;
  }

  /// The complete candidate of best score among the 8 branches at q1. Out of line, like
  /// nearest_pose: their tables are not in solve's frame, under every other stage.
  [[gnu::noinline]] Candidate best_at(const tiago_ik_detail::WristTarget<S>& t, S q1,
                                      const Joints& seed) const noexcept {
    std::array<Candidate, tiago_ik_detail::kBranches> all{};
    tiago_ik_detail::solve_all(geo_, t, q1, seed, all);
    Candidate best = tiago_ik_detail::solve_branch(geo_, t, q1, 0, seed);
    for (const Candidate& c : all) {
      if (c.complete && c.score() > best.score()) {
        best = c;
      }
    }
    return best;
  }

  /// A fixed number of DLS iterations (joint limits enforced throughout) from `start`: the
  /// nearest reachable pose, kOutOfReach or kOrientationUnreachable (kSolved if it converges).
  [[gnu::noinline]] IkResult<S, 7> nearest_pose(const tiago_ik_detail::WristTarget<S>& t,
                                                const math::Pose<S>& goal, const Joints& seed,
                                                Candidate start) const noexcept {
    if (!start.complete) {
      start = tiago_ik_detail::solve_branch(geo_, t, start.q[0], start.branch, seed);
    }
    return dls_refine(chain_, goal, start.q, dls_, tol_);
  }

  [[gnu::noinline]] IkResult<S, 7> finish(const Joints& q,
                                          const math::Pose<S>& goal) const noexcept {
    IkResult<S, 7> r;
    r.q = q;
    pose_error(chain_, q, goal, r.position_error_m, r.orientation_error_rad);
    r.status = classify(r.position_error_m, r.orientation_error_rad, tol_);
    return r;
  }

  ChainKinematics<S, 7> chain_;
  tiago_ik_detail::Geometry<S> geo_;
  TiagoIkConfig config_;
  IkTolerance<S> tol_;
  S step_{};
  S band_{};
  S warm_jump_{};
  S local_step_{};
  S range_{};
  S rotation_tol_{};
  S golden_ratio_{};
  DlsConfig<S> dls_{};
};

}  // namespace teleop::kinematics
