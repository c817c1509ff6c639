#pragma once
// One arm (free-form), Algorithm 1's inner loop: clutch (toggle or hold), control origin
// reset on engage, relative controller motion mapped to the hand target, IK, extension
// warning, gripper while engaged, menu homing; then the safety envelope (soft limits,
// per-joint velocity limits, IK jump rejection) and tracking-loss handling.

#include <array>
#include <concepts>
#include <cstdint>

#include "firmware/control/control_params.hpp"
#include "firmware/control/input_mapping.hpp"
#include "firmware/kinematics/dls_refine.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/robots/robot_spec.hpp"
#include "hal/status.hpp"

namespace teleop::control {

template <class S>
using ArmJoints = std::array<S, robots::kArmJoints>;

template <class S>
struct ArmIn {
  MappedHand<S> hand;
  bool link_alive = false;  ///< false: hold, pause, re-engage needed
  bool ik_tick = true;      ///< this arm may solve its IK this tick (arm_ik_period_ticks)
};

/// Per-arm flags, in side-neutral form; Core maps them to the left/right LimitFlag bits.
struct ArmFlags {
  bool joint_limit = false;    ///< a command sits at a soft limit
  bool reach = false;          ///< IK out of reach / orientation unreachable / rejected
  bool extension = false;      ///< extension above delta_arm
  bool velocity = false;       ///< a joint step was rate limited
  bool invalid_pose = false;   ///< NaN/Inf or non-unit quaternion
  bool tracking_lost = false;  ///< untracked or jumped this tick
};

template <class S>
struct ArmOut {
  ArmJoints<S> q_rad{};
  bool gripper_closed = false;
  bool engaged = false;
  bool homing = false;
  S extension_m = S(0);
  kinematics::IkStatus ik_status = kinematics::IkStatus::kSolved;
  ArmFlags flags{};
};

/// A solver whose search can be bounded: start(target, q_prev, job), resume(job, budget),
/// and has_answer(job) / conclude(job) when the budget ran out (TiagoArmIk).
template <class Ik, class S>
concept SlicedIk = requires(const Ik& ik, typename Ik::Job& job, const math::Pose<S>& target,
                            const typename Ik::Joints& q) {
  ik.start(target, q, job);
  { ik.resume(job, 0) } -> std::same_as<bool>;
  { ik.has_answer(job) } -> std::same_as<bool>;
  ik.conclude(job);
};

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

/// Ik: a solver with solve(target_in_torso_link, q_prev) and chain() (the analytic solvers
/// and DlsArmIk share this API); one with a sliced form (SlicedIk) also honours the
/// per-tick work budget.
template <class S, class Ik>
class ArmController {
 public:
  ArmController(const robots::RobotSpec& spec, std::size_t side, const ControlParams& p,
                double period_s) noexcept
      : ik_(spec.arms[side]),
        hold_mode_(p.clutch == ClutchMode::kHold),
        forward_extension_(p.extension_measure == ExtensionMeasure::kForward),
        scale_(math::from_double<S>(p.arm_motion_scale)),
        jump_m_(math::from_double<S>(p.tracking_jump_m)),
        ik_jump_(math::from_double<S>(p.arm_max_ik_jump_rad)),
        delta_arm_(math::from_double<S>(p.delta_arm_m)),
        limit_margin_(math::from_double<S>(p.joint_limit_flag_margin_rad)),
        ik_period_(p.arm_ik_period_ticks < 1 ? 1 : p.arm_ik_period_ticks),
        ik_work_(p.arm_ik_work_per_tick < 0 ? 0 : p.arm_ik_work_per_tick),
        mount_(math::pose_from_origin<S>(spec.arms[side].joints[0].origin).translation),
        torso_rot_(math::pose_from_origin<S>(spec.torso.lift_origin).rotation) {
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      const auto& js = spec.arms[side].joints[j];
      max_step_[j] = math::from_double<S>(js.max_velocity_radps * p.arm_velocity_scale * period_s);
      home_step_[j] =
          math::from_double<S>(js.max_velocity_radps * p.home_velocity_scale * period_s);
      home_[j] = math::clamp(math::from_double<S>(spec.home_q_rad[side][j]), ik_.chain().lower(j),
                             ik_.chain().upper(j));
    }
    extension_q_ = q_;
    extension_m_ = extension(q_);
  }

  /// Starts holding the measured joints (clamped into the soft limits): no motion at start.
  void reset(const ArmJoints<S>& measured, bool gripper_closed) noexcept {
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      q_[j] = math::clamp(measured[j], ik_.chain().lower(j), ik_.chain().upper(j));
    }
    gripper_closed_ = gripper_closed;
    engaged_ = false;
    homing_ = false;
    stop_motion();
  }

  ArmOut<S> step(const ArmIn<S>& in) noexcept {
    ArmOut<S> out;
    const MappedHand<S>& h = in.hand;
    bool engage_now = false;
    if (!in.link_alive) {
      pause();
      homing_ = false;
    } else {
      // Tracking: invalid, untracked or a jump larger than jump_m_ in one tick is a loss.
      const bool usable = h.pose.usable();
      bool jumped = false;
      if (usable) {
        if (has_last_ && jump_m_ < math::norm(math::Vec3<S>(h.pose.pose.translation - last_p_))) {
          jumped = true;
        }
        last_p_ = h.pose.pose.translation;
        has_last_ = true;
      } else {
        has_last_ = false;
      }
      out.flags.invalid_pose = !h.pose.valid;
      out.flags.tracking_lost = !usable || jumped;
      const bool lost = out.flags.tracking_lost;
      if (lost) {
        pause();
      }
      // Menu: edge starts homing (and pauses, so the arm does not fight the operator).
      if (h.menu && !prev_menu_) {
        homing_ = true;
        pause();
      }
      // Clutch.
      if (hold_mode_) {
        if (!h.grip) {
          need_release_ = false;
        }
        const bool want = h.grip && !need_release_ && !lost;
        if (want && !engaged_) {
          engage_now = true;
        } else if (!want && engaged_) {
          pause();
        }
      } else if (h.grip && !prev_grip_) {
        if (engaged_) {
          pause();
        } else if (!lost) {
          engage_now = true;
        }
      }
      if (engage_now) {
        // Reset the control origin: the hand target starts exactly at the current command,
        // so engaging never moves the arm (no IK this tick).
        engaged_ = true;
        homing_ = false;
        origin_c_ = h.pose.pose;
        origin_e_ = ik_.chain().fk(q_);
      } else if (engaged_) {
        track(h.pose.pose, in.ik_tick, out);
      }
      if (engaged_) {
        gripper_closed_ = h.trigger;  // while paused the gripper keeps its state
      }
      prev_grip_ = h.grip;
      prev_menu_ = h.menu;
    }
    if (homing_) {
      home_step(out);
    }
    out.q_rad = q_;
    out.gripper_closed = gripper_closed_;
    out.engaged = engaged_;
    out.homing = homing_;
    // An arm that did not move keeps its extension (most ticks of a paused or still arm):
    // one forward kinematics pass less.
    if (q_ != extension_q_) {
      extension_q_ = q_;
      extension_m_ = extension(q_);
    }
    out.extension_m = extension_m_;
    out.flags.extension = delta_arm_ < out.extension_m;
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      if (!(ik_.chain().lower(j) + limit_margin_ < q_[j]) ||
          !(q_[j] < ik_.chain().upper(j) - limit_margin_)) {
        out.flags.joint_limit = true;
      }
    }
    return out;
  }

  /// Arm extension [m] of joints q: from the arm_1 mount to the grasping point, Euclidean
  /// or its forward (torso +x) component, as the profile says.
  S extension(const ArmJoints<S>& q) const noexcept {
    const math::Vec3<S> d = ik_.chain().position(q) - mount_;
    return forward_extension_ ? d.x() : math::norm(d);
  }

  const Ik& ik() const noexcept { return ik_; }
  const ArmJoints<S>& home() const noexcept { return home_; }
  const ArmJoints<S>& command() const noexcept { return q_; }
  bool engaged() const noexcept { return engaged_; }
  bool homing() const noexcept { return homing_; }

 private:
  static constexpr bool kSliced = SlicedIk<Ik, S>;
  using Job = typename arm_detail::JobOf<Ik, S>::type;

  void pause() noexcept {
    if (engaged_ && hold_mode_) {
      need_release_ = true;  // dead-man: a held grip must be released and pressed again
    }
    engaged_ = false;
    stop_motion();
  }

  /// Whatever was under way stops: the rest of the glide belongs to a motion the operator
  /// let go of.
  void stop_motion() noexcept {
    pending_ = false;
    has_goal_ = false;
    glide_left_ = 0;
    last_status_ = kinematics::IkStatus::kSolved;
    last_reach_ = false;
  }

  /// Target = origin hand pose moved by the controller's motion since engage (scaled),
  /// the motion measured in the base frame and expressed in the torso link.
  math::Pose<S> hand_target(const math::Pose<S>& c) const noexcept {
    const math::Vec3<S> dp_base = (c.translation - origin_c_.translation) * scale_;
    const math::Mat3<S> dr_base = c.rotation * origin_c_.rotation.transpose();
    math::Pose<S> target;
    if (torso_identity_) {
      // The same bits as the general form (an exact identity), three products fewer.
      target.translation = origin_e_.translation + dp_base;
      target.rotation = dr_base * origin_e_.rotation;
    } else {
      target.translation = origin_e_.translation + torso_rot_.transpose() * dp_base;
      target.rotation = torso_rot_.transpose() * dr_base * torso_rot_ * origin_e_.rotation;
    }
    return target;
  }

  /// One engaged tick. On an IK tick the hand target is solved (a sliced solver within the
  /// tick's work budget, see ControlParams::arm_ik_work_per_tick) and an accepted answer
  /// becomes the glide's goal; every tick the command glides on toward it. Between IK
  /// ticks the status and reach flag are the last solve's.
  void track(const math::Pose<S>& c, bool ik_tick, ArmOut<S>& out) noexcept {
    if (ik_tick) {
      solve_tick(c);
    }
    out.ik_status = pending_ ? kinematics::IkStatus::kPending : last_status_;
    out.flags.reach = last_reach_;
    glide(out);
  }

  void solve_tick(const math::Pose<S>& c) noexcept {
    if constexpr (kSliced) {
      if (!pending_) {
        target_ = hand_target(c);
        ik_.start(target_, q_, job_);
      }
      bool done = ik_.resume(job_, ik_work_);
      if (!done && ik_.has_answer(job_)) {
        ik_.conclude(job_);  // the budget is spent, but the answer in hand solves the target
        done = true;
      }
      pending_ = !done;
      if (done) {
        accept(job_.result());
      }
    } else {
      target_ = hand_target(c);
      accept(ik_.solve(target_, q_));
    }
  }

  /// The safety envelope of an IK answer for target_: it becomes the glide's goal unless
  /// it is invalid, moves the hand no closer than the current command (out of reach), or
  /// jumps (a branch switch).
  void accept(const kinematics::IkResult<S, robots::kArmJoints>& r) noexcept {
    last_status_ = r.status;
    last_reach_ = true;
    glide_left_ = 0;
    has_goal_ = false;
    if (r.status == kinematics::IkStatus::kInvalidInput) {
      return;
    }
    if (r.status != kinematics::IkStatus::kSolved) {
      // Out of reach: follow the solver's nearest pose only while it brings the hand closer
      // than the current command does, so that a target beyond reach gives a still arm,
      // never one that chatters between nearest-pose answers.
      S now_p = S(0);
      S now_o = S(0);
      kinematics::pose_error(ik_.chain(), q_, target_, now_p, now_o);
      const S w = math::from_double<S>(0.1);  // 0.1 m per rad
      if (!(r.position_error_m + w * r.orientation_error_rad < now_p + w * now_o)) {
        return;
      }
    }
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      if (ik_jump_ < math::abs(r.q[j] - q_[j]) || !math::isfinite(r.q[j])) {
        return;  // a branch switch: hold the last valid solution
      }
    }
    last_reach_ = r.status != kinematics::IkStatus::kSolved;
    goal_ = r.q;
    has_goal_ = true;
    glide_left_ = ik_period_;
  }

  /// One tick toward the goal: the remaining way split evenly over the ticks left until the
  /// next answer, each joint within its speed limit and soft limits. While the next answer
  /// is pending the arm goes on closing on the last one (a valid answer for a target just
  /// passed), so that a long search does not also stop an arm that was catching up.
  void glide(ArmOut<S>& out) noexcept {
    if (glide_left_ <= 0) {
      if (!pending_ || !has_goal_ || q_ == goal_) {
        return;
      }
      glide_left_ = 1;
    }
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      const S way = goal_[j] - q_[j];
      const S d = glide_left_ == 1 ? way : way / S(glide_left_);
      const S dc = math::clamp(d, -max_step_[j], max_step_[j]);
      if (dc != d) {
        out.flags.velocity = true;
      }
      q_[j] = math::clamp(q_[j] + dc, ik_.chain().lower(j), ik_.chain().upper(j));
    }
    --glide_left_;
  }

  /// One tick along the straight joint-space line to home: the slowest joint (relative to
  /// its homing speed) sets the pace, so all joints arrive together and none exceeds its
  /// speed. Ends exactly at home.
  void home_step(ArmOut<S>& out) noexcept {
    S ratio = S(0);
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      ratio = math::max(ratio, math::abs(home_[j] - q_[j]) / home_step_[j]);
    }
    if (!(S(1) < ratio)) {
      q_ = home_;
      homing_ = false;
      return;
    }
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      q_[j] += (home_[j] - q_[j]) / ratio;
    }
    (void)out;
  }

  Ik ik_;
  bool hold_mode_;
  bool forward_extension_;
  S scale_, jump_m_, ik_jump_, delta_arm_, limit_margin_;
  int ik_period_;            ///< ticks per IK tick of this arm
  int ik_work_;              ///< work units per IK tick (0: unbounded)
  math::Vec3<S> mount_;      ///< arm_1 origin in the torso link [m]
  math::Mat3<S> torso_rot_;  ///< torso link rotation in the base frame
  /// torso_rot_ is exactly the identity (TIAGo) and S is fixed point: track skips it
  /// (floating point keeps the general form, whose bits the golden traces hold).
  bool torso_identity_ =
      math::ScalarTraits<S>::kIsFixedPoint && torso_rot_ == math::Mat3<S>::Identity();
  ArmJoints<S> max_step_{};  ///< [rad] per tick
  ArmJoints<S> home_step_{};
  ArmJoints<S> home_{};
  ArmJoints<S> q_{};
  bool gripper_closed_ = false;
  bool engaged_ = false;
  bool homing_ = false;
  bool need_release_ = false;
  bool prev_grip_ = false;
  bool prev_menu_ = false;
  bool has_last_ = false;
  math::Vec3<S> last_p_ = math::Vec3<S>::Zero();
  math::Pose<S> origin_c_{};
  math::Pose<S> origin_e_{};
  ArmJoints<S> extension_q_{};  ///< the joints extension_m_ belongs to (set in the constructor)
  S extension_m_{};
  Job job_{};               ///< the solve's search state (sliced solvers; off the stack)
  bool pending_ = false;    ///< job_ continues on the next IK tick
  math::Pose<S> target_{};  ///< the hand target of the latest (or pending) solve
  ArmJoints<S> goal_{};     ///< the accepted answer the command glides toward
  bool has_goal_ = false;   ///< goal_ is the latest solve's accepted answer
  int glide_left_ = 0;      ///< ticks of the glide still to go
  kinematics::IkStatus last_status_ = kinematics::IkStatus::kSolved;
  bool last_reach_ = false;  ///< the last solve raised the reach flag
};

}  // namespace teleop::control
