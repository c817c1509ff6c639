#pragma once
// Core<S, Profile>: one tick of the hybrid control loop, the paper's Algorithm 1 and
// Table I (line-by-line map in docs/control-loop.md). Pure: the same inputs in the same
// order give the same outputs. Time is the tick index times the fixed period; every piece
// of state is a member sized at compile time. The parameters are a run-time value,
// validated before the core is built (control_param_table.hpp).

#include <array>
#include <cstdint>

#include "firmware/control/arm_control.hpp"
#include "firmware/control/base_control.hpp"
#include "firmware/control/control_params.hpp"
#include "firmware/control/estop.hpp"
#include "firmware/control/head_control.hpp"
#include "firmware/control/input_mapping.hpp"
#include "firmware/control/lidar_guard.hpp"
#include "firmware/control/link_watchdog.hpp"
#include "firmware/control/pad_mapping.hpp"
#include "firmware/control/robot_profile.hpp"
#include "firmware/control/tick_report.hpp"
#include "firmware/control/torso_control.hpp"
#include "firmware/control/tracking_monitor.hpp"
#include "firmware/io/operator_input.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/math/rounding.hpp"

namespace teleop::control {

static_assert(io::kArmJoints == robots::kArmJoints, "the messages carry the robots' arms");

template <class S, class Profile>
requires RobotProfile<Profile, S>
class Core {
 public:
  using Scalar = S;
  using Ik = typename Profile::template ArmIk<S>;
  static constexpr const robots::RobotSpec& kSpec = Profile::kSpec;

  /// `params` must pass validate_params() (a programmer error otherwise: no run-time check
  /// in the tick); `config` is the run's, not the robot's.
  explicit Core(const ControlParams& params = Profile::kDefaultParams,
                const CoreConfig& config = {}) noexcept
      : params_(params),
        period_s_(1.0 / params.tick_rate_hz),
        ik_period_(params.arm_ik_period_ticks < 1
                       ? 1U
                       : static_cast<std::uint32_t>(params.arm_ik_period_ticks)),
        timeout_ticks_(math::round_to_u32(params.input_timeout_s * params.tick_rate_hz)),
        watchdog_(timeout_ticks_),
        estop_(math::round_to_u32(params.estop_hold_s * params.tick_rate_hz),
               math::round_to_u32(params.estop_confirm_s * params.tick_rate_hz)),
        mapper_(params),
        head_tracking_(math::from_double<S>(params.tracking_jump_m)),
        hand_tracking_{head_tracking_, head_tracking_},
        head_(kSpec.head, params.head_offset_rad, params.head_filter_cutoff_hz, period_s_),
        arms_{ArmController<S, Ik>(kSpec, robots::kLeft, params, period_s_),
              ArmController<S, Ik>(kSpec, robots::kRight, params, period_s_)},
        torso_(kSpec.torso, params.torso_step_m, params.torso_repeat_interval_s, period_s_),
        base_(kSpec.base,
              kSpec.base.max_vx_mps < params.base_max_linear_mps ? kSpec.base.max_vx_mps
                                                                 : params.base_max_linear_mps,
              params.base_max_yaw_radps, params.damping_alpha,
              PadShaper<S>{math::from_double<S>(params.pad_dead_zone),
                           math::from_double<S>(params.pad_saturation),
                           math::from_double<S>(params.pad_expo)},
              period_s_),
        guard_(kSpec.base.footprint_radius_m, params.guard_distance_m),
        report_(MiniMapBuilder<S>(kSpec.base.footprint_radius_m, params.proximity_red_m,
                                  params.proximity_caution_m),
                make_activity_thresholds(ActivityParams<S>{}, math::from_double<S>(period_s_)),
                HandSpeedMeter<S>(math::from_double<S>(period_s_), timeout_ticks_),
                Countdown<S>(config.time_limit_s, period_s_), torso_.lift_min(), torso_.lift_max()),
        margin_(math::from_double<S>(params.pad_margin)),
        delta_torso_(math::from_double<S>(params.delta_torso_m)),
        pan_yaw_gain_(math::from_double<S>(params.assist.head_pan_yaw_gain_per_s)),
        pan_lo_(math::from_double<S>(kSpec.head.pan_lower_rad)),
        pan_hi_(math::from_double<S>(kSpec.head.pan_upper_rad)) {}

  /// One tick. `in` is the latest operator sample (repeated with the same sequence when
  /// nothing new arrived), `state` the latest measured robot state.
  Output<S> step(const io::OperatorInput<S>& in, const io::RobotState<S>& state) noexcept {
    if (!started_) {
      start(in, state);
    }
    TickFacts<S> f;
    // Read: the link watchdog, then the input in the robot's frames and device mapping.
    const LinkState link = watchdog_.step(in.sequence);
    f.link_alive = link.alive;
    f.new_sample = link.new_sample;
    const MappedInput<S> m = mapper_.step(in);

    // The e-stop, before anything moves: while it is not clear every block holds as on a
    // lost link (arms pause, so each must be re-engaged after it clears).
    f.estop = estop_.step(estop_input(in, m, f.link_alive));
    const bool operate = f.link_alive && !f.estop.stopped;

    // Head (free-form). While the link is down the samples are stale: each monitor forgets
    // its reference, so the first sample after reconnection is never taken for a jump.
    if (!f.link_alive) {
      head_tracking_.forget();
      hand_tracking_[0].forget();
      hand_tracking_[1].forget();
    }
    f.head_tracked = head_tracking_.step(m.head);
    f.head = head_.step(HeadIn<S>{m.head.pose.rotation, f.head_tracked && operate});

    // Arms (free-form). With arm_ik_period_ticks = 2 the left arm solves on even ticks.
    bool extended = false;
    for (std::size_t i = 0; i < 2; ++i) {
      f.hands_tracked[i] = f.link_alive && hand_tracking_[i].step(m.hands[i].pose);
      const bool ik_tick = tick_ % ik_period_ == static_cast<std::uint32_t>(i) % ik_period_;
      f.arms[i] = arms_[i].step(ArmIn<S>{m.hands[i], operate, f.hands_tracked[i], ik_tick});
      extended = extended || f.arms[i].flags.extension;
    }

    // Pads: invalid values in either hand stop both pad consumers from reading them.
    f.pads_valid = pad_health(m);
    const MappedHand<S>& right = m.hands[robots::kRight];
    const PadDirection dir = classify_pad(right.pad, right.pad_pressed, margin_);

    // Torso (constrained).
    f.torso =
        torso_.step(TorsoIn<S>{dir, operate && f.pads_valid, base_must_stop(f) || f.estop.stopped});

    // Safety-aware damping (Algorithm 1): an arm extended beyond delta_arm, or the torso
    // height target T_z above delta_torso in the lift-joint coordinate. The target, not the
    // ramping command: damping starts with the press that raises T_z, not 0.3 s later.
    f.damping = extended || (torso_.has_lift() && delta_torso_ < f.torso.target_m);

    // Base (constrained): pads, damping, the LiDAR guard, the e-stop, then the hard caps
    // (speed, acceleration) last, the guard re-imposed by reduction only (base_control.hpp).
    // The arms' and head's hard caps (soft joint limits, velocity) are their blocks' last
    // step likewise, after homing, gliding and filtering.
    const GuardCone<S> cone =
        guard_.step(report_.minimap(state.scan), state.scan.sequence, state.base);
    f.base = base_.step(base_input(m, dir, f, cone));

    Output<S> out = report_.assemble(tick_, f, m, state);
    ++tick_;
    return out;
  }

  /// The robot side lost the robot's state and has it again: the next step starts over from
  /// the state it measures then (as the first tick does, so nothing jumps toward a command
  /// held from before), with the arms paused and the base ramping up from rest. The e-stop
  /// latch and the tick count are kept.
  void resync() noexcept { started_ = false; }

  std::uint32_t tick() const noexcept { return tick_; }
  const ControlParams& params() const noexcept { return params_; }
  /// The fixed tick period [s].
  double period_s() const noexcept { return period_s_; }
  /// Torso height target [m] (the command follows it under the speed limit).
  S torso_target_m() const noexcept { return torso_.target(); }
  const ArmController<S, Ik>& arm(std::size_t side) const noexcept { return arms_[side]; }
  const HeadController<S>& head() const noexcept { return head_; }

 private:
  /// First tick: every command starts at the measured state, so starting never moves.
  void start(const io::OperatorInput<S>& in, const io::RobotState<S>& state) noexcept {
    started_ = true;
    watchdog_.reset(in.sequence);
    head_.reset(state.head_pan_tilt_rad);
    io::Command<S> previous{};
    for (std::size_t i = 0; i < 2; ++i) {
      const S half_open = math::from_double<S>(kSpec.gripper.max_opening_m * 0.5);
      arms_[i].reset(state.arm_q_rad[i], state.gripper_opening_m[i] < half_open);
      previous.arm_q_rad[i] = arms_[i].command();
    }
    torso_.reset(state.torso_lift_m);
    base_.reset();
    previous.head_pan_tilt_rad = state.head_pan_tilt_rad;
    previous.torso_lift_m = torso_.target();
    report_.reset(previous);
  }

  /// Both hands' pad values valid this tick; counts the ticks they have not been.
  bool pad_health(const MappedInput<S>& m) noexcept {
    const bool valid = m.hands[0].buttons_valid && m.hands[1].buttons_valid;
    if (valid) {
      invalid_pad_ticks_ = 0;
    } else if (invalid_pad_ticks_ < timeout_ticks_ + 1U) {
      ++invalid_pad_ticks_;
    }
    return valid;
  }

  /// The link is lost, or the pads have been invalid for longer than the link timeout.
  bool base_must_stop(const TickFacts<S>& f) const noexcept {
    return !f.link_alive || timeout_ticks_ < invalid_pad_ticks_;
  }

  static EstopIn estop_input(const io::OperatorInput<S>& in, const MappedInput<S>& m,
                             bool link_alive) noexcept {
    const MappedHand<S>& l = m.hands[robots::kLeft];
    const MappedHand<S>& r = m.hands[robots::kRight];
    const bool valid = l.buttons_valid && r.buttons_valid;
    EstopIn e;
    e.packet = in.estop;
    e.gesture = estop_gesture(in);
    e.both_triggers = valid && l.trigger && r.trigger;
    e.any_trigger = !valid || l.trigger || r.trigger;
    e.link_alive = link_alive;
    return e;
  }

  BaseIn<S> base_input(const MappedInput<S>& m, PadDirection dir, const TickFacts<S>& f,
                       const GuardCone<S>& cone) const noexcept {
    const MappedHand<S>& left = m.hands[robots::kLeft];
    BaseIn<S> bi;
    bi.left_pad = left.pad;
    bi.left_drives = left.pad_drives;
    bi.right_pad = dir;
    bi.right_x = m.hands[robots::kRight].pad[0];
    bi.damping = f.damping;
    bi.stop = base_must_stop(f);
    bi.hold = !f.pads_valid;
    bi.estop = f.estop.stopped;
    bi.guard = cone;
    if (params_.assist.base_yaw_at_head_pan_limit && (f.head.limits & io::kLimitHeadPan) != 0U) {
      // Turn toward where the operator looks: the pan the head cannot follow.
      const S pan = f.head.pan_unclamped_rad;
      bi.extra_yaw_radps = pan_yaw_gain_ * (pan - math::clamp(pan, pan_lo_, pan_hi_));
    }
    return bi;
  }

  ControlParams params_;
  double period_s_;
  std::uint32_t ik_period_;      ///< ticks per IK tick of each arm
  std::uint32_t timeout_ticks_;  ///< ticks without a new sample before the link is lost
  LinkWatchdog watchdog_;
  Estop estop_;
  InputMapper<S> mapper_;
  TrackingMonitor<S> head_tracking_;
  std::array<TrackingMonitor<S>, 2> hand_tracking_;
  HeadController<S> head_;
  std::array<ArmController<S, Ik>, 2> arms_;
  TorsoController<S> torso_;
  BaseController<S> base_;
  LidarGuard<S> guard_;
  TickReport<S> report_;
  S margin_, delta_torso_, pan_yaw_gain_, pan_lo_, pan_hi_;

  bool started_ = false;
  std::uint32_t tick_ = 0;
  std::uint32_t invalid_pad_ticks_ = 0;
};

}  // namespace teleop::control
