#pragma once
// Analytic IK of the TIAGo arm (family R-2R-R-3R; derivation in docs/ik_tiago.md): the
// solver's interface. q1 is the free parameter: for a fixed q1 the other six joints have a
// closed form with up to 8 branches (tiago_ik_detail.hpp), and a bounded, deterministic
// search over q1 that starts at the previous q1 resolves the redundancy
// (tiago_ik_search.hpp). The search is a sequence of small steps over a caller-owned
// TiagoIkJob (tiago_ik_job.hpp), so that it can be cut into slices (start / resume /
// has_answer / conclude) for a tick's work budget; solve() runs it in one call.

#include <array>
#include <cstddef>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/detail/ik_input.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/kinematics/tiago_ik_config.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_job.hpp"
#include "firmware/kinematics/tiago_ik_search.hpp"

namespace teleop::kinematics {

/// Analytic IK of one TIAGo arm on scalar S (see the file comment).
template <class S>
class TiagoArmIk {
  using Stage = typename TiagoIkJob<S>::Stage;
  using Search = tiago_ik_detail::Search<S>;

 public:
  using Joints = std::array<S, 7>;
  using Job = TiagoIkJob<S>;

  /// Work units of the steps resume() cuts a solve into (one unit: one branch evaluation,
  /// about 13k instructions in Q16.16 on a Cortex-M3; docs/targets.md). A call always takes
  /// one step, so a budget below the largest step (these, and 1 + bisection_steps for a
  /// local step) still makes progress but may be exceeded by that step.
  /// A sample's elbow stage (and its cut halves).
  static constexpr int kElbowUnits = Search::kElbowUnits;
  /// One elbow solution's 4 branches.
  static constexpr int kHalfUnits = Search::kHalfUnits;
  /// One DLS iteration (frames, Jacobian, 2 solves).
  static constexpr int kDlsIterationUnits = Search::kDlsIterationUnits;

  /// `spec`: the arm as make_arm in firmware/robots builds it (either side).
  explicit TiagoArmIk(const ArmSpec& spec,
                      const TiagoIkConfig& config = default_tiago_ik_config<S>(),
                      const IkTolerance<S>& tolerance = default_ik_tolerance<S>()) noexcept
      : search_(spec, config, tolerance) {}

  /// target: grasping-point pose in the chain base (torso link) frame, the frame
  /// chain().fk() answers in, checked as every solver checks it (detail/ik_input.hpp) and
  /// solved with its rotation re-orthonormalised. q_prev: previous joints (warm) or a
  /// mid-range seed (cold); non-finite entries are replaced by mid-range. Bounded work; the
  /// joints returned are inside the soft limits always. The whole solve in one call: start,
  /// then resume without a budget.
  IkResult<S, 7> solve(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    Job job;
    start(target, q_prev, job);
    resume(job, 0);
    return job.result();
  }

  /// Starts a solve (see solve) in `job`, replacing any solve in progress. Checks and
  /// prepares the target only: no branch is evaluated until resume.
  void start(const math::Pose<S>& target, const Joints& q_prev, Job& job) const noexcept {
    job.seed_ = detail::sanitize_seed(search_.chain(), q_prev);
    if (!detail::valid_target(target)) {
      job.result_ = detail::invalid_input_result(job.seed_);
      job.stage_ = Job::Stage::kDone;
      return;
    }
    job.goal_ = detail::orthonormalised(target);
    job.target_ = tiago_ik_detail::wrist_target(search_.geometry(), job.goal_);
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
      const int units = search_.step_units(job);
      if (budget > 0 && used > 0 && used + units > budget) {
        return false;
      }
      used += units;
      search_.step(job);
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
      case Stage::kSingular:
      case Stage::kPolish:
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
      search_.warm_step(job);
    }
    switch (job.stage_) {
      case Stage::kLocal:
        if (job.have_) {
          search_.finish(job, job.found_.q);
        } else if (job.warm_.feasible()) {
          search_.finish(job, job.warm_.q);
        } else {
          search_.settle(job, job.best_any_);
        }
        break;
      case Stage::kScan:
        if (job.have_) {
          search_.finish(job, job.found_.q);
        } else {
          search_.settle(job, job.best_any_);
        }
        break;
      case Stage::kBestAt:
        search_.settle(job, job.warm_);
        break;
      case Stage::kRank:
      case Stage::kSingular:
        search_.settle(job, job.best_any_);
        break;
      case Stage::kPolish:
        search_.finish(job, job.dls_q_);
        break;
      case Stage::kGolden:
        search_.settle(job,
                       job.golden_.step >= 0 && job.golden_.best.score() > job.best_any_.score()
                           ? job.golden_.best
                           : job.best_any_);
        break;
      case Stage::kNearest:
        search_.finish(job, job.dls_q_);
        break;
      case Stage::kWarm:
      case Stage::kIdle:
      case Stage::kDone:
        break;
    }
    job.stage_ = Stage::kIdle;
  }

  /// Forward kinematics of the arm this solver inverts.
  const ChainKinematics<S, 7>& chain() const noexcept { return search_.chain(); }

  /// What kSolved means here.
  const IkTolerance<S>& tolerance() const noexcept { return search_.tolerance(); }

  /// The middle of every joint's soft range: the cold-start seed.
  Joints mid_range() const noexcept {
    const tiago_ik_detail::Geometry<S>& g = search_.geometry();
    Joints q{};
    for (std::size_t i = 0; i < 7; ++i) {
      q[i] = (g.lo[i] + g.hi[i]) / S(2);
    }
    return q;
  }

 private:
  Search search_;
};

/// TiagoArmIk with the microcontroller configuration (kTiagoMcuIkConfig).
template <class S>
class TiagoMcuArmIk : public TiagoArmIk<S> {
 public:
  explicit TiagoMcuArmIk(const ArmSpec& spec) noexcept : TiagoArmIk<S>(spec, kTiagoMcuIkConfig) {}
};

}  // namespace teleop::kinematics
