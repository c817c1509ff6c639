#pragma once
// An engaged arm's IK and the glide of its command (the IK schedule): on the arm's IK tick
// the hand target is solved (a sliced solver within the tick's work budget,
// ControlParams::arm_ik_work_per_tick) and an accepted answer becomes the goal; every tick
// the command glides toward the goal in equal steps until the next answer is due, each joint
// within its speed and soft limits. The safety envelope of an answer (invalid, out of reach
// and no closer, or a branch jump) lives here, in accept().
//
// Catch-up: a hand that the command lags by more than kDirectM (a fast hand) is not
// solved at once; the solve's target is a waypoint one step from the command's pose
// toward the hand, seeded by the command, and the command glides toward that answer with
// its steps scaled as a whole (direction kept) to the speed limits. So the tool follows the
// Cartesian line toward the hand, never a long joint-space line, and the branch-jump test
// still applies to every answer. One solve an IK tick, as without it; a search that took
// several IK ticks makes the next step as many steps long, so the arm keeps moving
// meanwhile.

#include <array>
#include <cstddef>

#include "firmware/control/arm_ik_concept.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/math/rotation.hpp"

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
  /// per IK tick (0: unbounded); `catch_up_step`: the catch-up step [m, plus 0.1 m per rad
  /// of orientation] per IK tick (0: off, every solve is the hand itself).
  ArmIkSchedule(const kinematics::ArmSpec& spec, const Joints& max_step, S ik_jump_rad,
                int ik_period, int ik_work, S catch_up_step = S(0)) noexcept
      : ik_(spec),
        max_step_(max_step),
        ik_jump_(ik_jump_rad),
        ik_period_(ik_period),
        ik_work_(ik_work),
        catch_up_step_(catch_up_step) {}

  /// Whatever was under way stops: the rest of the glide belongs to a motion the operator
  /// let go of.
  void stop() noexcept {
    pending_ = false;
    has_goal_ = false;
    glide_left_ = 0;
    last_status_ = kinematics::IkStatus::kSolved;
    last_reach_ = false;
    on_goal_pose_ = false;
    waypoint_ = false;
    line_ = false;
    search_ticks_ = 0;
    last_search_ticks_ = 1;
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
  /// The latest (or pending) solve's target: the hand, or a catch-up waypoint toward it.
  const math::Pose<S>& solve_target() const noexcept { return target_; }
  /// True when that target is a catch-up waypoint.
  bool catching_up() const noexcept { return waypoint_; }

 private:
  static constexpr bool kSliced = SlicedIk<Ik, S>;
  using Job = typename arm_detail::JobOf<Ik, S>::type;

  template <class TargetFn>
  void solve_tick(const TargetFn& make_target, const Joints& q) noexcept {
    if constexpr (kSliced) {
      int work = ik_work_;
      if (!pending_) {
        // The catch-up's work (the command's FK: one unit; a waypoint too: two) is charged
        // to this tick's budget, so a bounded tick stays bounded (one unit left at least).
        const int spent = begin(make_target(), q);
        work = work - spent < 1 ? (work < 1 ? work : 1) : work - spent;
        ik_.start(target_, q, job_);
        search_ticks_ = 0;
      }
      ++search_ticks_;
      bool done = ik_.resume(job_, work);
      if (!done && ik_.has_answer(job_)) {
        ik_.conclude(job_);  // the budget is spent, but the answer in hand solves the target
        done = true;
      }
      pending_ = !done;
      if (done) {
        last_search_ticks_ = search_ticks_;
        accept(job_.result(), q);
      }
    } else {
      begin(make_target(), q);
      accept(ik_.solve(target_, q), q);
    }
  }

  /// Sets a new solve's target: the hand itself, or, when the hand is more than kDirectM
  /// (and one catch-up step) from the command's pose, the waypoint one step along the line
  /// from that pose toward it (position linear, orientation about one axis, in the same
  /// proportion). After a waypoint answer that was not taken (a limit or the reach
  /// boundary in the way of the line) the hand itself is solved once. Returns the work it
  /// did in units of the search's budget: 1 for the command's FK, 2 with a waypoint.
  int begin(const math::Pose<S>& hand, const Joints& q) noexcept {
    waypoint_ = false;
    const bool hand_only = direct_next_;
    direct_next_ = false;
    if (!(S(0) < catch_up_step_) || hand_only) {
      target_ = hand;
      return 0;
    }
    // The command's pose: the last target itself when the command sits on its solved
    // answer (no FK on a tracking tick), else its FK.
    const bool on_goal = on_goal_pose_ && has_goal_ && q == goal_;
    const math::Pose<S> from = on_goal ? target_ : ik_.chain().fk(q);
    target_ = hand;
    // As far as the arm could go at catch-up speed during the next search, taken to last
    // as long as the previous one (at most kMaxStretch IK ticks).
    const S step =
        catch_up_step_ * S(last_search_ticks_ < kMaxStretch ? last_search_ticks_ : kMaxStretch);
    // The trigger is the tool point's lag: a hand that only turns faster than the wrist is
    // solved itself (its tool point stays put, and a wrist at its limits may need another
    // configuration that no short step finds).
    const math::Vec3<S> dp = hand.translation - from.translation;
    const S lp = math::norm(dp);
    // A hand within kDirectM is solved itself: over so short a way the joint-space glide
    // stays within a millimetre or so of the Cartesian line, and the solver's own choice of
    // redundancy for the hand (q1 along its band) keeps a slow hand's arm as quick as ever.
    if (!(math::max(step, math::from_double<S>(kDirectM)) < lp)) {
      return on_goal ? 0 : 1;
    }
    // The rotation's logarithm only when the orientation lags too (entries differ by more
    // than 0.01): a hand that only moves keeps its orientation at every waypoint.
    S e = S(0);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        e = math::max(e, math::abs(hand.rotation(i, j) - from.rotation(i, j)));
      }
    }
    const bool turns = math::from_double<S>(0.01) < e;
    const math::Vec3<S> rv =
        turns ? math::rotation_log(math::Mat3<S>(from.rotation.transpose() * hand.rotation))
              : math::Vec3<S>::Zero();
    const S lo = turns ? math::norm(rv) : S(0);
    const S cost = lp + kReachWeight() * lo;
    const S t = step / cost;
    step_ = step;
    target_.translation = from.translation + dp * t;
    if (turns && math::from_double<S>(1e-3) < lo) {
      target_.rotation = from.rotation * math::axis_angle_to_matrix<S>(rv / lo, lo * t);
    }
    waypoint_ = true;
    return on_goal ? 1 : 2;
  }

  static S kReachWeight() noexcept { return math::from_double<S>(0.1); }  // 0.1 m per rad

  /// An answer becomes the goal unless it is invalid, moves the hand no closer than the
  /// current command (out of reach), or jumps (a branch switch). The glide toward a
  /// catch-up answer keeps its direction.
  void accept(const kinematics::IkResult<S, kN>& r, const Joints& q) noexcept {
    last_status_ = r.status;
    last_reach_ = true;
    glide_left_ = 0;
    has_goal_ = false;
    on_goal_pose_ = false;
    line_ = false;
    direct_next_ = waypoint_;  // cleared below once the answer is taken
    if (r.status == kinematics::IkStatus::kInvalidInput) {
      return;
    }
    if (r.status != kinematics::IkStatus::kSolved) {
      // Follow the solver's nearest pose only while it brings the hand closer than the
      // current command does: a target beyond reach gives a still arm, never one that
      // chatters between nearest-pose answers. The command is one step from a waypoint
      // (no FK needed).
      S now = step_;
      if (!waypoint_) {
        S now_p = S(0);
        S now_o = S(0);
        kinematics::pose_error(ik_.chain(), q, target_, now_p, now_o);
        now = now_p + kReachWeight() * now_o;
      }
      if (!(r.position_error_m + kReachWeight() * r.orientation_error_rad < now)) {
        return;
      }
    }
    for (std::size_t j = 0; j < kN; ++j) {
      if (ik_jump_ < math::abs(r.q[j] - q[j]) || !math::isfinite(r.q[j])) {
        return;  // a branch switch: hold the last valid solution
      }
    }
    direct_next_ = false;
    last_reach_ = r.status != kinematics::IkStatus::kSolved;
    goal_ = r.q;
    line_ = waypoint_;
    on_goal_pose_ = r.status == kinematics::IkStatus::kSolved;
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
    Joints d{};
    for (std::size_t j = 0; j < kN; ++j) {
      const S way = goal_[j] - q[j];
      d[j] = glide_left_ == 1 ? way : way / S(glide_left_);
    }
    bool limited = false;
    if (line_) {
      // Toward a catch-up answer the step is scaled as a whole, so the tool stays on the
      // waypoint's line to first order; clamping each joint on its own would turn it off.
      // The joint furthest over its cap, found without dividing (|d_j| m_k > |d_k| m_j),
      // sets the one scale (a division is a library call on a Cortex-M3).
      std::size_t worst = kN;
      for (std::size_t j = 0; j < kN; ++j) {
        const S a = math::abs(d[j]);
        if (max_step_[j] < a &&
            (worst == kN || math::abs(d[worst]) * max_step_[j] < a * max_step_[worst])) {
          worst = j;
        }
      }
      if (worst < kN) {
        limited = true;
        const S s = max_step_[worst] / math::abs(d[worst]);
        for (S& dj : d) {
          dj = dj * s;
        }
      }
    }
    for (std::size_t j = 0; j < kN; ++j) {
      const S dc = math::clamp(d[j], -max_step_[j], max_step_[j]);  // and always per joint
      limited = limited || dc != d[j];
      q[j] = math::clamp(q[j] + dc, ik_.chain().lower(j), ik_.chain().upper(j));
    }
    --glide_left_;
    return limited;
  }

  Ik ik_;
  Joints max_step_;  ///< [rad] per tick
  S ik_jump_;
  int ik_period_;              ///< ticks per IK tick of this arm
  int ik_work_;                ///< work units per IK tick (0: unbounded)
  Job job_{};                  ///< the solve's search state (sliced solvers; off the stack)
  bool pending_ = false;       ///< job_ continues on the next IK tick
  S catch_up_step_;            ///< [m + 0.1 m/rad] per IK tick; 0: off
  math::Pose<S> target_{};     ///< the latest (or pending) solve's target: hand or waypoint
  bool waypoint_ = false;      ///< target_ is a catch-up waypoint short of the hand
  bool line_ = false;          ///< the goal is a catch-up answer: glide with the direction kept
  bool direct_next_ = false;   ///< the last waypoint answer was not taken: next, the hand
  S step_ = S(0);              ///< the command's distance to the waypoint [m + 0.1 m/rad]
  int search_ticks_ = 0;       ///< IK ticks the current search has run
  int last_search_ticks_ = 1;  ///< IK ticks the last finished search took
  static constexpr int kMaxStretch = 4;  ///< longest catch-up step, in steps
  /// [m + 0.1 m/rad] a lag up to this is solved at the hand itself (no waypoint)
  static constexpr double kDirectM = 0.02;
  bool on_goal_pose_ = false;  ///< goal_ is target_'s exact answer (FK(goal_) ~ target_)
  Joints goal_{};              ///< the accepted answer the command glides toward
  bool has_goal_ = false;      ///< goal_ is the latest solve's accepted answer
  int glide_left_ = 0;         ///< ticks of the glide still to go
  kinematics::IkStatus last_status_ = kinematics::IkStatus::kSolved;
  bool last_reach_ = false;
};

}  // namespace teleop::control
