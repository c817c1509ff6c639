#pragma once
// Core<S, Profile>: one tick of the hybrid control loop (the paper's Algorithm 1 and
// Table I, made exact in DESIGN section 4; line-by-line map in docs/control-loop.md).
// Pure: the same inputs in the same order give the same outputs. Time is the tick index
// times the fixed period; every piece of state is a member sized at compile time.

#include <array>
#include <cstdint>

#include "firmware/control/arm_control.hpp"
#include "firmware/control/base_control.hpp"
#include "firmware/control/control_params.hpp"
#include "firmware/control/head_control.hpp"
#include "firmware/control/input_mapping.hpp"
#include "firmware/control/minimap.hpp"
#include "firmware/control/pad_mapping.hpp"
#include "firmware/control/torso_control.hpp"
#include "firmware/math/rounding.hpp"
#include "firmware/measures/activity.hpp"
#include "hal/command.hpp"
#include "hal/operator_input.hpp"
#include "hal/robot_state.hpp"
#include "hal/status.hpp"
#include "hal/tick_record.hpp"

namespace teleop::control {

/// What one tick produces: the command for the robot, the GUI frame and the log record.
template <class S>
struct Output {
  hal::Command<S> command;
  hal::Status<S> status;
  hal::TickRecord<S> record;
};

/// Profile: kSpec (robots::RobotSpec), kParams (ControlParams), template ArmIk<S>.
template <class S, class Profile>
class Core {
 public:
  using Scalar = S;
  using Ik = typename Profile::template ArmIk<S>;
  static constexpr const robots::RobotSpec& kSpec = Profile::kSpec;
  static constexpr ControlParams kParams = Profile::kParams;
  static constexpr double kPeriodS = 1.0 / kParams.tick_rate_hz;
  static constexpr std::uint32_t kIkPeriod =
      kParams.arm_ik_period_ticks < 1 ? 1U
                                      : static_cast<std::uint32_t>(kParams.arm_ik_period_ticks);
  /// Ticks without a new sample before the link counts as lost (100 ms at 500 Hz = 50).
  static constexpr std::uint32_t kTimeoutTicks =
      math::round_to_u32(kParams.input_timeout_s * kParams.tick_rate_hz);

  explicit Core(const CoreConfig& config = {}) noexcept
      : config_(config),
        mapper_(kParams),
        head_(kSpec.head, kParams.head_offset_rad, kParams.head_filter_cutoff_hz, kPeriodS),
        arms_{ArmController<S, Ik>(kSpec, robots::kLeft, kParams, kPeriodS),
              ArmController<S, Ik>(kSpec, robots::kRight, kParams, kPeriodS)},
        torso_(kSpec.torso, kParams.torso_step_m, kParams.torso_repeat_interval_s, kPeriodS),
        base_(kSpec.base, min_d(kParams.base_max_linear_mps, kSpec.base.max_vx_mps),
              kParams.base_max_yaw_radps, kParams.damping_alpha,
              PadShaper<S>{math::from_double<S>(kParams.pad_dead_zone),
                           math::from_double<S>(kParams.pad_saturation),
                           math::from_double<S>(kParams.pad_expo)},
              kPeriodS),
        minimap_(kSpec.base.footprint_radius_m, kParams.proximity_red_m,
                 kParams.proximity_caution_m),
        activity_(measures::make_activity_thresholds(measures::ActivityParams<S>{},
                                                     math::from_double<S>(kPeriodS))),
        margin_(math::from_double<S>(kParams.pad_margin)),
        delta_torso_(math::from_double<S>(kParams.delta_torso_m)),
        jump_m_(math::from_double<S>(kParams.tracking_jump_m)),
        pan_yaw_gain_(math::from_double<S>(kParams.assist.head_pan_yaw_gain_per_s)) {}

  /// One tick. `in` is the latest operator sample (repeated with the same sequence when
  /// nothing new arrived), `state` the latest measured robot state.
  Output<S> step(const hal::OperatorInput<S>& in, const hal::RobotState<S>& state) noexcept {
    if (!started_) {
      start(in, state);
    }
    Output<S> out;
    std::uint32_t limits = 0;
    std::uint32_t input_flags = 0;

    // Link watchdog: a sample is new when its sequence changes; no clock is read.
    const bool new_sample = in.sequence != last_sequence_;
    if (new_sample) {
      last_sequence_ = in.sequence;
      ticks_since_sample_ = 0;
    } else if (ticks_since_sample_ < kTimeoutTicks + 1U) {
      ++ticks_since_sample_;
    }
    const bool link_alive = !(kTimeoutTicks < ticks_since_sample_);
    if (!link_alive) {
      input_flags |= hal::kInputLost;
    }

    // Read and convert (OpenXR -> REP-103, device mapping) in one place.
    const MappedInput<S> m = mapper_.step(in);

    // Head (free-form).
    bool head_usable = m.head.usable();
    if (!m.head.valid) {
      input_flags |= hal::kInputInvalidHead;
    }
    if (m.head.usable()) {
      if (has_head_p_ && jump_m_ < math::norm(math::Vec3<S>(m.head.pose.translation - head_p_))) {
        head_usable = false;
      }
      head_p_ = m.head.pose.translation;
      has_head_p_ = true;
    } else {
      has_head_p_ = false;
    }
    if (!head_usable) {
      input_flags |= hal::kInputTrackingLostHead;
    }
    const HeadOut<S> head = head_.step(HeadIn<S>{m.head.pose.rotation, head_usable && link_alive});
    limits |= head.limits;
    out.command.head_pan_tilt_rad = head.pan_tilt_rad;

    // Arms (free-form), per side.
    constexpr std::array<std::uint32_t, 2> kJointBit{hal::kLimitLeftArmJoint,
                                                     hal::kLimitRightArmJoint};
    constexpr std::array<std::uint32_t, 2> kReachBit{hal::kLimitLeftArmReach,
                                                     hal::kLimitRightArmReach};
    constexpr std::array<std::uint32_t, 2> kExtBit{hal::kLimitLeftArmExtension,
                                                   hal::kLimitRightArmExtension};
    constexpr std::array<std::uint32_t, 2> kInvalidBit{hal::kInputInvalidLeft,
                                                       hal::kInputInvalidRight};
    constexpr std::array<std::uint32_t, 2> kLostBit{hal::kInputTrackingLostLeft,
                                                    hal::kInputTrackingLostRight};
    bool extended = false;
    for (std::size_t i = 0; i < 2; ++i) {
      // With arm_ik_period_ticks = 2 the left arm solves on even ticks, the right on odd.
      const bool ik_tick = tick_ % kIkPeriod == static_cast<std::uint32_t>(i) % kIkPeriod;
      const ArmOut<S> a = arms_[i].step(ArmIn<S>{m.hands[i], link_alive, ik_tick});
      out.command.arm_q_rad[i] = a.q_rad;
      out.command.gripper_closed[i] = a.gripper_closed;
      limits |= a.flags.joint_limit ? kJointBit[i] : 0U;
      limits |= a.flags.reach ? kReachBit[i] : 0U;
      limits |= a.flags.extension ? kExtBit[i] : 0U;
      limits |= a.flags.velocity ? static_cast<std::uint32_t>(hal::kLimitJointVelocity) : 0U;
      input_flags |= a.flags.invalid_pose ? kInvalidBit[i] : 0U;
      input_flags |= a.flags.tracking_lost ? kLostBit[i] : 0U;
      extended = extended || a.flags.extension;
      hal::ArmStatus<S>& as = out.status.arms[i];
      as.engaged = a.engaged;
      as.homing = a.homing;
      as.gripper_closed = a.gripper_closed;
      as.extension_warning = a.flags.extension;
      as.extension_m = a.extension_m;
      as.ik_status = static_cast<std::uint8_t>(a.ik_status);
      out.record.engaged[i] = a.engaged;
      out.record.extension_m[i] = a.extension_m;
    }

    // Pads: invalid values in either hand stop both pad consumers from reading them.
    const bool pads_valid = m.hands[0].buttons_valid && m.hands[1].buttons_valid;
    if (!pads_valid) {
      input_flags |= hal::kInputInvalidPads;
      if (invalid_pad_ticks_ < kTimeoutTicks + 1U) {
        ++invalid_pad_ticks_;
      }
    } else {
      invalid_pad_ticks_ = 0;
    }
    const MappedHand<S>& right = m.hands[robots::kRight];
    const MappedHand<S>& left = m.hands[robots::kLeft];
    const PadDirection dir = classify_pad(right.pad, right.pad_pressed, margin_);

    // Torso (constrained).
    const TorsoOut<S> torso = torso_.step(TorsoIn<S>{dir, link_alive && pads_valid});
    limits |= torso.limits;
    out.command.torso_lift_m = torso.lift_m;

    // Safety-aware damping: either arm extended beyond delta_arm, or the torso above
    // delta_torso in the profile's coordinate (the lift joint).
    const bool damping = extended || (torso_.has_lift() && delta_torso_ < torso.lift_m);

    // Base (constrained).
    BaseIn<S> bi;
    bi.left_pad = left.pad;
    bi.left_drives = left.pad_drives;
    bi.right_pad = dir;
    bi.right_x = right.pad[0];
    bi.damping = damping;
    bi.stop = !link_alive || kTimeoutTicks < invalid_pad_ticks_;
    bi.hold = !pads_valid;
    if (kParams.assist.base_yaw_at_head_pan_limit && (head.limits & hal::kLimitHeadPan) != 0U) {
      // Turn toward where the operator looks: the pan the head cannot follow.
      constexpr S kPanLo = math::from_double<S>(kSpec.head.pan_lower_rad);
      constexpr S kPanHi = math::from_double<S>(kSpec.head.pan_upper_rad);
      const S beyond = head.pan_unclamped_rad - math::clamp(head.pan_unclamped_rad, kPanLo, kPanHi);
      bi.extra_yaw_radps = pan_yaw_gain_ * beyond;
    }
    const BaseOut<S> base = base_.step(bi);
    limits |= base.limits;
    out.command.base = base.twist;

    // Status (the GUI frame).
    const hal::MiniMap<S>& mm = minimap_.step(state.scan);
    out.status.tick = tick_;
    out.status.torso_lift_m = torso.lift_m;
    const S range = torso_.lift_max() - torso_.lift_min();
    out.status.torso_fraction = S(0) < range ? (torso.lift_m - torso_.lift_min()) / range : S(0);
    out.status.damping_active = damping;
    out.status.minimap = mm;
    out.status.has_time_limit = has_time_limit_;
    if (has_time_limit_) {
      if constexpr (math::ScalarTraits<S>::kIsFixedPoint) {
        // In ticks (converted once): no double arithmetic in a fixed-point tick.
        constexpr S kPeriod = math::from_double<S>(kPeriodS);
        constexpr S kPeriod4096 = math::from_double<S>(kPeriodS * 4096.0);
        const std::uint32_t ticks_left = limit_ticks_ > tick_ ? limit_ticks_ - tick_ : 0U;
        out.status.remaining_s = S(static_cast<int>(ticks_left / 4096U)) * kPeriod4096 +
                                 S(static_cast<int>(ticks_left % 4096U)) * kPeriod;
      } else {
        const double remaining = config_.time_limit_s - static_cast<double>(tick_) * kPeriodS;
        out.status.remaining_s = math::from_double<S>(remaining > 0.0 ? remaining : 0.0);
      }
    }
    out.status.limits_hit = limits;
    out.status.input_flags = input_flags;

    // Tick record (logs and the study's measures).
    out.record.tick = tick_;
    out.record.command = out.command;
    out.record.active = measures::active_flags(prev_command_, out.command, out.record.engaged,
                                               state.torso_lift_m, activity_);
    hand_speeds(m, new_sample, out.record.hand_speed_mps);
    out.record.damping_active = damping;
    out.record.min_obstacle_m = mm.min_distance_m;
    out.record.limits_hit = limits;
    out.record.input_flags = input_flags;

    prev_command_ = out.command;
    ++tick_;
    return out;
  }

  std::uint32_t tick() const noexcept { return tick_; }
  /// Torso height target [m] (the command follows it under the speed limit).
  S torso_target_m() const noexcept { return torso_.target(); }
  const ArmController<S, Ik>& arm(std::size_t side) const noexcept { return arms_[side]; }
  const HeadController<S>& head() const noexcept { return head_; }

 private:
  static constexpr double min_d(double a, double b) noexcept { return b < a ? b : a; }

  /// First tick: every command starts at the measured state, so starting never moves.
  void start(const hal::OperatorInput<S>& in, const hal::RobotState<S>& state) noexcept {
    started_ = true;
    last_sequence_ = in.sequence;
    head_.reset(state.head_pan_tilt_rad);
    for (std::size_t i = 0; i < 2; ++i) {
      constexpr S half_open = math::from_double<S>(kSpec.gripper.max_opening_m * 0.5);
      arms_[i].reset(state.arm_q_rad[i], state.gripper_opening_m[i] < half_open);
      prev_command_.arm_q_rad[i] = arms_[i].command();
    }
    torso_.reset(state.torso_lift_m);
    prev_command_.head_pan_tilt_rad = state.head_pan_tilt_rad;
    prev_command_.torso_lift_m = torso_.target();
  }

  /// Controller speed [m/s] in the robot frame, from consecutive new samples (a repeated
  /// sample carries no motion information, so the last speed is kept until the next one).
  void hand_speeds(const MappedInput<S>& m, bool new_sample, std::array<S, 2>& out) noexcept {
    if (ticks_since_speed_sample_ <= kTimeoutTicks) {
      ++ticks_since_speed_sample_;
    }
    if (new_sample) {
      for (std::size_t i = 0; i < 2; ++i) {
        const MappedPose<S>& p = m.hands[i].pose;
        // After a gap longer than the timeout the motion between samples is no speed.
        if (p.usable() && speed_ref_valid_[i] && ticks_since_speed_sample_ <= kTimeoutTicks) {
          constexpr S kPeriod = math::from_double<S>(kPeriodS);
          const S dt = kPeriod * S(static_cast<int>(ticks_since_speed_sample_));
          hand_speed_[i] = math::norm(math::Vec3<S>(p.pose.translation - speed_ref_[i])) / dt;
        } else {
          hand_speed_[i] = S(0);
        }
        speed_ref_valid_[i] = p.usable();
        if (p.usable()) {
          speed_ref_[i] = p.pose.translation;
        }
      }
      ticks_since_speed_sample_ = 0;
    }
    out = hand_speed_;
  }

  CoreConfig config_;
  InputMapper<S> mapper_;
  HeadController<S> head_;
  std::array<ArmController<S, Ik>, 2> arms_;
  TorsoController<S> torso_;
  BaseController<S> base_;
  MiniMapBuilder<S> minimap_;
  measures::ActivityThresholds<S> activity_;
  S margin_, delta_torso_, jump_m_, pan_yaw_gain_;

  bool started_ = false;
  std::uint32_t tick_ = 0;
  std::uint32_t last_sequence_ = 0;
  std::uint32_t ticks_since_sample_ = 0;
  std::uint32_t invalid_pad_ticks_ = 0;
  bool has_head_p_ = false;
  math::Vec3<S> head_p_ = math::Vec3<S>::Zero();
  hal::Command<S> prev_command_{};
  std::array<math::Vec3<S>, 2> speed_ref_{math::Vec3<S>::Zero(), math::Vec3<S>::Zero()};
  std::array<bool, 2> speed_ref_valid_{};
  std::array<S, 2> hand_speed_{};
  std::uint32_t ticks_since_speed_sample_ = 0;
  // The countdown, converted once (config_ is initialised first).
  bool has_time_limit_ = config_.time_limit_s > 0.0;
  std::uint32_t limit_ticks_ =
      has_time_limit_ ? math::round_to_u32(config_.time_limit_s / kPeriodS) : 0U;
};

}  // namespace teleop::control
