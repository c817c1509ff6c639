#pragma once
// The tick's bookkeeping, apart from Algorithm 1: from what each block did this tick, the
// status frame for the operator's GUI (limit and input flags, arm states, torso gauge,
// mini-map, countdown) and the tick record for the logs and the study's measures (the
// command, which components were active, hand speeds).

#include <array>
#include <cstdint>

#include "firmware/control/activity.hpp"
#include "firmware/control/arm_control.hpp"
#include "firmware/control/base_control.hpp"
#include "firmware/control/countdown.hpp"
#include "firmware/control/estop.hpp"
#include "firmware/control/hand_speed.hpp"
#include "firmware/control/head_control.hpp"
#include "firmware/control/input_mapping.hpp"
#include "firmware/control/minimap.hpp"
#include "firmware/control/torso_control.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/io/status.hpp"
#include "firmware/io/tick_record.hpp"

namespace teleop::control {

/// What one tick produces: the command for the robot, the GUI frame and the log record.
template <class S>
struct Output {
  io::Command<S> command;
  io::Status<S> status;
  io::TickRecord<S> record;
};

/// What the blocks of one tick found and produced.
template <class S>
struct TickFacts {
  bool link_alive = false;
  bool new_sample = false;
  bool head_tracked = false;
  std::array<bool, 2> hands_tracked{};
  bool pads_valid = true;
  HeadOut<S> head;
  std::array<ArmOut<S>, 2> arms{};
  TorsoOut<S> torso;
  bool damping = false;
  EstopOut estop;
  BaseOut<S> base;
};

/// Per-tick status and record assembly, and the state it needs across ticks.
template <class S>
class TickReport {
 public:
  /// `torso_lo`/`torso_hi`: the lift's travel [m], for the gauge.
  TickReport(const MiniMapBuilder<S>& minimap, const ActivityThresholds<S>& activity,
             const HandSpeedMeter<S>& speeds, const Countdown<S>& countdown, S torso_lo,
             S torso_hi) noexcept
      : minimap_(minimap),
        activity_(activity),
        speeds_(speeds),
        countdown_(countdown),
        torso_lo_(torso_lo),
        torso_range_(torso_hi - torso_lo) {}

  /// The mini-map of `scan` (built once per scan; the guard reads it before the base).
  const io::MiniMap<S>& minimap(const io::RangeScan<S>& scan) noexcept {
    return minimap_.step(scan);
  }

  /// The first tick's previous command: the measured state, so nothing counts as moved.
  void reset(const io::Command<S>& previous) noexcept {
    prev_command_ = previous;
    activity_.reset();
  }

  Output<S> assemble(std::uint32_t tick, const TickFacts<S>& f, const MappedInput<S>& m,
                     const io::RobotState<S>& state) noexcept {
    Output<S> out;
    io::Command<S>& c = out.command;
    c.head_pan_tilt_rad = f.head.pan_tilt_rad;
    c.torso_lift_m = f.torso.lift_m;
    c.base = f.base.twist;
    std::uint32_t limits = f.head.limits | f.torso.limits | f.base.limits;
    std::uint32_t inputs = input_flags(f, m);
    for (std::size_t i = 0; i < 2; ++i) {
      const ArmOut<S>& a = f.arms[i];
      c.arm_q_rad[i] = a.q_rad;
      c.gripper_closed[i] = a.gripper_closed;
      limits |= arm_limit_bits(a.flags, i);
      io::ArmStatus<S>& as = out.status.arms[i];
      as.engaged = a.engaged;
      as.homing = a.homing;
      as.gripper_closed = a.gripper_closed;
      // Algorithm 1 warns while the arm is driven; the damping rule and the limit bit use
      // the extension either way.
      as.extension_warning = a.flags.extension && a.engaged;
      as.extension_m = a.extension_m;
      as.ik_status = static_cast<std::uint8_t>(a.ik_status);
      out.record.engaged[i] = a.engaged;
      out.record.extension_m[i] = a.extension_m;
    }

    io::Status<S>& s = out.status;
    const io::MiniMap<S>& mm = minimap_.step(state.scan);
    s.tick = tick;
    s.torso_lift_m = f.torso.lift_m;
    s.torso_fraction = S(0) < torso_range_ ? (f.torso.lift_m - torso_lo_) / torso_range_ : S(0);
    s.damping_active = f.damping;
    s.minimap = mm;
    s.has_time_limit = countdown_.active();
    s.remaining_s = countdown_.remaining_s(tick);
    s.limits_hit = limits;
    s.input_flags = inputs;
    s.estop = f.estop.state;
    s.guard_active = f.base.guard_active;

    io::TickRecord<S>& r = out.record;
    r.tick = tick;
    r.command = c;
    r.active = activity_.step(prev_command_, c, r.engaged, state.torso_lift_m);
    r.hand_speed_mps = speeds_.step(m.hands, f.new_sample);
    r.damping_active = f.damping;
    r.min_obstacle_m = mm.min_distance_m;
    r.limits_hit = limits;
    r.input_flags = inputs;
    prev_command_ = c;
    return out;
  }

 private:
  static std::uint32_t arm_limit_bits(const ArmFlags& a, std::size_t side) noexcept {
    constexpr std::array<std::uint32_t, 2> kJoint{io::kLimitLeftArmJoint, io::kLimitRightArmJoint};
    constexpr std::array<std::uint32_t, 2> kReach{io::kLimitLeftArmReach, io::kLimitRightArmReach};
    constexpr std::array<std::uint32_t, 2> kExt{io::kLimitLeftArmExtension,
                                                io::kLimitRightArmExtension};
    std::uint32_t bits = 0;
    bits |= a.joint_limit ? kJoint[side] : 0U;
    bits |= a.reach ? kReach[side] : 0U;
    bits |= a.extension ? kExt[side] : 0U;
    bits |= a.velocity ? static_cast<std::uint32_t>(io::kLimitJointVelocity) : 0U;
    return bits;
  }

  static std::uint32_t input_flags(const TickFacts<S>& f, const MappedInput<S>& m) noexcept {
    constexpr std::array<std::uint32_t, 2> kInvalid{io::kInputInvalidLeft, io::kInputInvalidRight};
    constexpr std::array<std::uint32_t, 2> kLost{io::kInputTrackingLostLeft,
                                                 io::kInputTrackingLostRight};
    std::uint32_t bits = 0;
    bits |= f.link_alive ? 0U : static_cast<std::uint32_t>(io::kInputLost);
    bits |= m.head.valid ? 0U : static_cast<std::uint32_t>(io::kInputInvalidHead);
    bits |= f.head_tracked ? 0U : static_cast<std::uint32_t>(io::kInputTrackingLostHead);
    bits |= f.pads_valid ? 0U : static_cast<std::uint32_t>(io::kInputInvalidPads);
    bits |= f.estop.stopped ? static_cast<std::uint32_t>(io::kInputEstop) : 0U;
    for (std::size_t i = 0; i < 2; ++i) {
      // A hand's health is judged only while the link is alive (otherwise it is not read).
      if (f.link_alive) {
        bits |= m.hands[i].pose.valid ? 0U : kInvalid[i];
        bits |= f.hands_tracked[i] ? 0U : kLost[i];
      }
    }
    return bits;
  }

  MiniMapBuilder<S> minimap_;
  ArmActivityMeter<S> activity_;
  HandSpeedMeter<S> speeds_;
  Countdown<S> countdown_;
  S torso_lo_, torso_range_;
  io::Command<S> prev_command_{};
};

}  // namespace teleop::control
