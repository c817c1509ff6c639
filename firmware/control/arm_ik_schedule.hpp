#pragma once
// An engaged arm's IK and the glide of its command (the IK schedule): on the arm's IK tick
// the hand target is solved (a sliced solver within the tick's work budget,
// ControlParams::arm_ik_work_per_tick) and an accepted answer becomes the goal; every tick
// the command glides toward the goal in equal steps until the next answer is due, each joint
// within its speed and soft limits. The safety envelope of an answer (invalid, out of reach
// and no closer, or a branch jump) lives here, in accept().

#include <array>
#include <cstddef>

#include "firmware/control/arm_ik_concept.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"

namespace teleop::control {

namespace arm_detail {
/// A one-call solver's search state: none.
struct NoJob {};
template <class Ik, class S, bool kSliced = SlicedIk<Ik, S>>
struct JobOf {
  using type = NoJob;
};
template <class Ik, class S>
struct JobOf<Ik, S, true> {
  using type = typename Ik::Job;
};
}  // namespace arm_detail

/// The schedule's answer to one tick.
struct ScheduleOut {
  kinematics::IkStatus ik_status = kinematics::IkStatus::kSolved;
  bool reach = false;     ///< the last solve raised the reach flag
  bool velocity = false;  ///< a joint step was rate limited this tick
};

template <class S, class Ik>
requires ArmIk<Ik, S>
class ArmIkSchedule {
 public:
  static constexpr std::size_t kN = kinematics::kArmJoints;
  using Joints = std::array<S, kN>;

  /// `max_step`: per-joint speed limit [rad per tick]; `ik_jump_rad`: the largest accepted
  /// joint change of an answer; `ik_period`: ticks per IK tick (>= 1); `ik_work`: work units
  /// per IK tick (0: unbounded).
  ArmIkSchedule(const kinematics::ArmSpec& spec, const Joints& max_step, S ik_jump_rad,
                int ik_period, int ik_work) noexcept
      : ik_(spec),
        max_step_(max_step),
        ik_jump_(ik_jump_rad),
        ik_period_(ik_period),
        ik_work_(ik_work) {}

  /// Whatever was under way stops: the rest of the glide belongs to a motion the operator
  /// let go of.
  void stop() noexcept {
    pending_ = false;
    has_goal_ = false;
    glide_left_ = 0;
    last_status_ = kinematics::IkStatus::kSolved;
    last_reach_ = false;
  }

  /// One engaged tick for command `q`. `make_target()` gives the hand target in the torso
  /// link; it is called only when a new solve starts. Between IK ticks the status and reach
  /// flag are the last solve's.
  template <class TargetFn>
  ScheduleOut tick(bool ik_tick, const TargetFn& make_target, Joints& q) noexcept {
    if (ik_tick) {
      solve_tick(make_target, q);
    }
    ScheduleOut out;
    out.ik_status = pending_ ? kinematics::IkStatus::kPending : last_status_;
    out.reach = last_reach_;
    out.velocity = glide(q);
    return out;
  }

  const Ik& ik() const noexcept { return ik_; }

 private:
  static constexpr bool kSliced = SlicedIk<Ik, S>;
  using Job = typename arm_detail::JobOf<Ik, S>::type;

  template <class TargetFn>
  void solve_tick(const TargetFn& make_target, const Joints& q) noexcept {
    if constexpr (kSliced) {
      if (!pending_) {
        target_ = make_target();
        ik_.start(target_, q, job_);
      }
      bool done = ik_.resume(job_, ik_work_);
      if (!done && ik_.has_answer(job_)) {
        ik_.conclude(job_);  // the budget is spent, but the answer in hand solves the target
        done = true;
      }
      pending_ = !done;
      if (done) {
        accept(job_.result(), q);
      }
    } else {
      target_ = make_target();
      accept(ik_.solve(target_, q), q);
    }
  }

  /// An answer becomes the goal unless it is invalid, moves the hand no closer than the
  /// current command (out of reach), or jumps (a branch switch).
  void accept(const kinematics::IkResult<S, kN>& r, const Joints& q) noexcept {
    last_status_ = r.status;
    last_reach_ = true;
    glide_left_ = 0;
    has_goal_ = false;
    if (r.status == kinematics::IkStatus::kInvalidInput) {
      return;
    }
    if (r.status != kinematics::IkStatus::kSolved) {
      // Follow the solver's nearest pose only while it brings the hand closer than the
      // current command does: a target beyond reach gives a still arm, never one that
      // chatters between nearest-pose answers.
      S now_p = S(0);
      S now_o = S(0);
      kinematics::pose_error(ik_.chain(), q, target_, now_p, now_o);
      const S w = math::from_double<S>(0.1);  // 0.1 m per rad
      if (!(r.position_error_m + w * r.orientation_error_rad < now_p + w * now_o)) {
        return;
      }
    }
    for (std::size_t j = 0; j < kN; ++j) {
      if (ik_jump_ < math::abs(r.q[j] - q[j]) || !math::isfinite(r.q[j])) {
        return;  // a branch switch: hold the last valid solution
      }
    }
    last_reach_ = r.status != kinematics::IkStatus::kSolved;
    goal_ = r.q;
    has_goal_ = true;
    glide_left_ = ik_period_;
  }

  /// One tick toward the goal: the remaining way split evenly over the ticks left until the
  /// next answer. While the next answer is pending the arm goes on closing on the last one
  /// (a valid answer for a target just passed), so that a long search does not also stop an
  /// arm that was catching up. True when a joint was rate limited.
  bool glide(Joints& q) noexcept {
    if (glide_left_ <= 0) {
      if (!pending_ || !has_goal_ || q == goal_) {
        return false;
      }
      glide_left_ = 1;
    }
    bool limited = false;
    for (std::size_t j = 0; j < kN; ++j) {
      const S way = goal_[j] - q[j];
      const S d = glide_left_ == 1 ? way : way / S(glide_left_);
      const S dc = math::clamp(d, -max_step_[j], max_step_[j]);
      limited = limited || dc != d;
      q[j] = math::clamp(q[j] + dc, ik_.chain().lower(j), ik_.chain().upper(j));
    }
    --glide_left_;
    return limited;
  }

  Ik ik_;
  Joints max_step_;  ///< [rad] per tick
  S ik_jump_;
  int ik_period_;           ///< ticks per IK tick of this arm
  int ik_work_;             ///< work units per IK tick (0: unbounded)
  Job job_{};               ///< the solve's search state (sliced solvers; off the stack)
  bool pending_ = false;    ///< job_ continues on the next IK tick
  math::Pose<S> target_{};  ///< the hand target of the latest (or pending) solve
  Joints goal_{};           ///< the accepted answer the command glides toward
  bool has_goal_ = false;   ///< goal_ is the latest solve's accepted answer
  int glide_left_ = 0;      ///< ticks of the glide still to go
  kinematics::IkStatus last_status_ = kinematics::IkStatus::kSolved;
  bool last_reach_ = false;
};

}  // namespace teleop::control
