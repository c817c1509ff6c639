#pragma once
// One arm (free-form), Algorithm 1's inner loop: the clutch, the control origin reset on
// engage, relative controller motion mapped to the hand target, the IK schedule and glide,
// the gripper while engaged, menu homing, then the extension and limit flags. The blocks
// each live in a file of their own (clutch, arm_ik_schedule, arm_homing).

#include <array>
#include <cstdint>

#include "firmware/control/arm_homing.hpp"
#include "firmware/control/arm_ik_schedule.hpp"
#include "firmware/control/clutch.hpp"
#include "firmware/control/control_params.hpp"
#include "firmware/control/input_mapping.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::control {

template <class S>
using ArmJoints = std::array<S, robots::kArmJoints>;

template <class S>
struct ArmIn {
  MappedHand<S> hand;
  bool link_alive = false;  ///< false: hold, pause, re-engage needed
  bool tracked = false;     ///< the hand's pose is usable and did not jump (TrackingMonitor)
  bool ik_tick = true;      ///< this arm may solve its IK this tick (arm_ik_period_ticks)
};

/// Per-arm flags, in side-neutral form; the tick report maps them to left/right bits.
struct ArmFlags {
  bool joint_limit = false;  ///< a command sits at a soft limit
  bool reach = false;        ///< IK out of reach / orientation unreachable / rejected
  bool extension = false;    ///< extension above delta_arm
  bool velocity = false;     ///< a joint step was rate limited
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

template <class S, class Ik>
requires ArmIk<Ik, S>
class ArmController {
 public:
  ArmController(const robots::RobotSpec& spec, std::size_t side, const ControlParams& p,
                double period_s) noexcept
      : clutch_(p.clutch),
        schedule_(spec.arms[side], steps(spec, side, p.arm_velocity_scale, period_s),
                  math::from_double<S>(p.arm_max_ik_jump_rad),
                  p.arm_ik_period_ticks < 1 ? 1 : p.arm_ik_period_ticks,
                  p.arm_ik_work_per_tick < 0 ? 0 : p.arm_ik_work_per_tick,
                  math::from_double<S>(p.arm_catch_up_mps * period_s *
                                       (p.arm_ik_period_ticks < 1 ? 1 : p.arm_ik_period_ticks))),
        homing_(home_pose(spec, side, schedule_.ik().chain()),
                steps(spec, side, p.home_velocity_scale, period_s)),
        forward_extension_(p.extension_measure == ExtensionMeasure::kForward),
        scale_(math::from_double<S>(p.arm_motion_scale)),
        delta_arm_(math::from_double<S>(p.delta_arm_m)),
        limit_margin_(math::from_double<S>(p.joint_limit_flag_margin_rad)),
        mount_(math::pose_from_origin<S>(spec.arms[side].joints[0].origin).translation),
        torso_rot_(math::pose_from_origin<S>(spec.torso.lift_origin).rotation) {
    extension_q_ = q_;
    extension_m_ = extension(q_);
  }

  /// Starts holding the measured joints (clamped into the soft limits): no motion at start.
  void reset(const ArmJoints<S>& measured, bool gripper_closed) noexcept {
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      q_[j] = math::clamp(measured[j], chain().lower(j), chain().upper(j));
    }
    gripper_closed_ = gripper_closed;
    clutch_.reset();
    homing_active_ = false;
    schedule_.stop();
  }

  ArmOut<S> step(const ArmIn<S>& in) noexcept {
    ArmOut<S> out;
    const MappedHand<S>& h = in.hand;
    const ClutchOut c = clutch_.step(ClutchIn{in.link_alive, in.tracked, h.grip, h.menu});
    if (c.paused) {
      schedule_.stop();
    }
    if (!in.link_alive) {
      homing_active_ = false;
    }
    if (c.menu_pressed) {
      homing_active_ = true;
    }
    if (c.engaged_now) {
      // Reset the control origin: the hand target starts exactly at the current command,
      // so engaging never moves the arm (no IK this tick).
      homing_active_ = false;
      origin_c_ = h.pose.pose;
      origin_e_ = chain().fk(q_);
    } else if (c.engaged) {
      const ScheduleOut s = schedule_.tick(
          in.ik_tick, [&] { return hand_target(h.pose.pose); }, q_);
      out.ik_status = s.ik_status;
      out.flags.reach = s.reach;
      out.flags.velocity = s.velocity;
    }
    if (c.engaged) {
      gripper_closed_ = h.trigger;  // while paused the gripper keeps its state
    }
    if (homing_active_ && homing_.step(q_)) {
      homing_active_ = false;
    }
    out.q_rad = q_;
    out.gripper_closed = gripper_closed_;
    out.engaged = c.engaged;
    out.homing = homing_active_;
    // An arm that did not move keeps its extension (most ticks of a paused or still arm).
    if (q_ != extension_q_) {
      extension_q_ = q_;
      extension_m_ = extension(q_);
    }
    out.extension_m = extension_m_;
    out.flags.extension = delta_arm_ < out.extension_m;
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      if (!(chain().lower(j) + limit_margin_ < q_[j]) ||
          !(q_[j] < chain().upper(j) - limit_margin_)) {
        out.flags.joint_limit = true;
      }
    }
    return out;
  }

  /// Arm extension [m] of joints q: from the arm_1 mount to the grasping point, Euclidean
  /// or its forward (torso +x) component, as the parameters say.
  S extension(const ArmJoints<S>& q) const noexcept {
    const math::Vec3<S> d = chain().position(q) - mount_;
    return forward_extension_ ? d.x() : math::norm(d);
  }

  const Ik& ik() const noexcept { return schedule_.ik(); }
  const ArmJoints<S>& home() const noexcept { return homing_.home(); }
  const ArmJoints<S>& command() const noexcept { return q_; }
  bool engaged() const noexcept { return clutch_.engaged(); }
  bool homing() const noexcept { return homing_active_; }

 private:
  const auto& chain() const noexcept { return schedule_.ik().chain(); }

  /// Per-joint step [rad per tick]: max velocity x `scale` x `period_s`.
  static ArmJoints<S> steps(const robots::RobotSpec& spec, std::size_t side, double scale,
                            double period_s) noexcept {
    ArmJoints<S> s{};
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      s[j] = math::from_double<S>(spec.arms[side].joints[j].max_velocity_radps * scale * period_s);
    }
    return s;
  }

  /// The start pose, clamped into the solver's soft limits.
  template <class Chain>
  static ArmJoints<S> home_pose(const robots::RobotSpec& spec, std::size_t side,
                                const Chain& chain) noexcept {
    ArmJoints<S> h{};
    for (std::size_t j = 0; j < robots::kArmJoints; ++j) {
      h[j] = math::clamp(math::from_double<S>(spec.home_q_rad[side][j]), chain.lower(j),
                         chain.upper(j));
    }
    return h;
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

  Clutch clutch_;
  ArmIkSchedule<S, Ik> schedule_;
  ArmHoming<S, robots::kArmJoints> homing_;
  bool forward_extension_;
  S scale_, delta_arm_, limit_margin_;
  math::Vec3<S> mount_;      ///< arm_1 origin in the torso link [m]
  math::Mat3<S> torso_rot_;  ///< torso link rotation in the base frame
  /// torso_rot_ is exactly the identity (TIAGo) and S is fixed point: hand_target skips it,
  /// with the same bits. Floating point keeps the general form: only a microcontroller's
  /// tick needs the three products it saves.
  bool torso_identity_ =
      math::ScalarTraits<S>::kIsFixedPoint && torso_rot_ == math::Mat3<S>::Identity();
  ArmJoints<S> q_{};
  bool gripper_closed_ = false;
  bool homing_active_ = false;
  math::Pose<S> origin_c_{};
  math::Pose<S> origin_e_{};
  ArmJoints<S> extension_q_{};  ///< the joints extension_m_ belongs to
  S extension_m_{};
};

}  // namespace teleop::control
