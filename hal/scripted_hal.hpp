#pragma once
// A test HAL: plays back a scripted operator and closes the loop with a trivial plant
// (joints, grippers, head and torso reach their commands in one tick; the base integrates
// its commanded twist). Deterministic, no heap: the script and the sink are value types.

#include <cstdint>

#include "firmware/math/scalar.hpp"
#include "hal/hal.hpp"

namespace teleop::hal {

/// A sink that drops everything (the default).
struct NullSink {
  template <class S>
  void operator()(const io::Command<S>&, const io::Status<S>&,
                  const io::TickRecord<S>&) const noexcept {}
};

/// Script: callable as `void(std::uint32_t tick, io::OperatorInput<S>& in)`, filling the
/// operator's sample for that tick. Sink: callable with (command, status, record) after
/// each tick (log_record is the last call of a tick).
template <class S, class Script, class Sink = NullSink>
class ScriptedHal {
 public:
  ScriptedHal(Script script, const io::RobotState<S>& initial, double period_s,
              Sink sink = Sink{}) noexcept
      : script_(script), sink_(sink), state_(initial), period_(math::from_double<S>(period_s)) {}

  void read_input(io::OperatorInput<S>& in) noexcept {
    script_(tick_, in);
    input_ = in;
  }
  void read_state(io::RobotState<S>& st) noexcept { st = state_; }
  void write_command(const io::Command<S>& c) noexcept {
    command_ = c;
    // The trivial plant: positions follow at once; the base integrates in the odom frame.
    state_.arm_q_rad = c.arm_q_rad;
    state_.head_pan_tilt_rad = c.head_pan_tilt_rad;
    state_.torso_lift_m = c.torso_lift_m;
    for (std::size_t i = 0; i < 2; ++i) {
      state_.gripper_opening_m[i] = c.gripper_closed[i] ? S(0) : gripper_open_m_;
    }
    io::BaseState<S>& b = state_.base;
    const S cy = math::cos(b.yaw_rad);
    const S sy = math::sin(b.yaw_rad);
    b.x_m += (cy * c.base.vx_mps - sy * c.base.vy_mps) * period_;
    b.y_m += (sy * c.base.vx_mps + cy * c.base.vy_mps) * period_;
    b.yaw_rad = math::wrap_angle(b.yaw_rad + c.base.wz_radps * period_);
    b.vx_mps = c.base.vx_mps;
    b.vy_mps = c.base.vy_mps;
    b.wz_radps = c.base.wz_radps;
  }
  void publish_status(const io::Status<S>& s) noexcept { status_ = s; }
  void log_record(const io::TickRecord<S>& r) noexcept {
    record_ = r;
    sink_(command_, status_, record_);
    ++tick_;
  }

  /// The robot's state as the plant has it now [SI].
  io::RobotState<S>& state() noexcept { return state_; }
  const io::Command<S>& last_command() const noexcept { return command_; }
  const io::Status<S>& last_status() const noexcept { return status_; }
  const io::TickRecord<S>& last_record() const noexcept { return record_; }
  const io::OperatorInput<S>& last_input() const noexcept { return input_; }
  std::uint32_t tick() const noexcept { return tick_; }
  Sink& sink() noexcept { return sink_; }

 private:
  Script script_;
  Sink sink_;
  io::RobotState<S> state_;
  S period_;
  S gripper_open_m_ = math::from_double<S>(0.09);
  std::uint32_t tick_ = 0;
  io::OperatorInput<S> input_{};
  io::Command<S> command_{};
  io::Status<S> status_{};
  io::TickRecord<S> record_{};
};

}  // namespace teleop::hal
