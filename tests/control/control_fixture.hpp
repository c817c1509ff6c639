#pragma once
// A small closed loop for the control tests: an operator sample that is fresh every tick
// (sequence + 1), a robot whose joints follow the command at once, and helpers that move
// the operator's controllers in the OpenXR stage frame.

#include <array>
#include <cstdint>

#include "firmware/control/core.hpp"
#include "firmware/profiles/profiles.hpp"
#include "tests/support/clear_scan.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::control::testing {

/// Multiplies a loop count by TELEOP_TEST_SCALE (the ASan preset sets 0.1), at least 1.
using test_support::scaled;

/// The robot at rest: both arms at home, head level, torso at `lift_m`, nothing in sight.
template <class S, class Profile>
io::RobotState<S> initial_state(double lift_m = 0.0) {
  io::RobotState<S> st{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < io::kArmJoints; ++j) {
      st.arm_q_rad[i][j] = math::from_double<S>(Profile::kSpec.home_q_rad[i][j]);
    }
    st.gripper_opening_m[i] = math::from_double<S>(Profile::kSpec.gripper.max_opening_m);
  }
  st.torso_lift_m = math::from_double<S>(lift_m);
  test_support::fill_clear_scan(st.scan);
  return st;
}

/// An operator standing still: headset level at 1.6 m, hands in front at chest height,
/// everything tracked, no button pressed (OpenXR stage frame: x right, y up, -z forward).
template <class S>
io::OperatorInput<S> resting_input(io::InputDevice device = io::InputDevice::kViveWand) {
  io::OperatorInput<S> in{};
  in.device = device;
  in.sequence = 1;
  in.head.tracked = true;
  in.head.pose.position_m = {S(0), math::from_double<S>(1.6), S(0)};
  const std::array<double, 2> side_x{-0.2, 0.2};
  for (std::size_t i = 0; i < 2; ++i) {
    in.hands[i].pose.tracked = true;
    in.hands[i].pose.pose.position_m = {math::from_double<S>(side_x[i]), math::from_double<S>(1.1),
                                        math::from_double<S>(-0.3)};
  }
  return in;
}

/// Core plus its trivial plant, one tick per call.
template <class S, class Profile = profiles::TiagoProfile>
struct Loop {
  using CoreT = Core<S, Profile>;
  explicit Loop(double lift_m = 0.0, CoreConfig cfg = {},
                io::InputDevice device = io::InputDevice::kViveWand,
                const ControlParams& params = Profile::kDefaultParams)
      : core(params, cfg), in(resting_input<S>(device)), state(initial_state<S, Profile>(lift_m)) {}
  /// The profile's robot run with other parameters.
  explicit Loop(const ControlParams& params, double lift_m = 0.0)
      : Loop(lift_m, {}, io::InputDevice::kViveWand, params) {}

  /// One tick with a fresh sample: the plant then follows the command.
  Output<S> tick() {
    ++in.sequence;
    return tick_stale();
  }
  /// One tick repeating the previous sample (same sequence).
  Output<S> tick_stale() {
    const Output<S> out = core.step(in, state);
    state.arm_q_rad = out.command.arm_q_rad;
    state.head_pan_tilt_rad = out.command.head_pan_tilt_rad;
    state.torso_lift_m = out.command.torso_lift_m;
    last = out;
    return out;
  }
  /// Runs n fresh ticks, returns the last output.
  Output<S> run(int n) {
    for (int i = 0; i < n; ++i) {
      tick();
    }
    return last;
  }
  /// Moves hand i by (dx, dy, dz) [m] in the OpenXR stage frame.
  void move_hand(std::size_t i, double dx, double dy, double dz) {
    auto& p = in.hands[i].pose.pose.position_m;
    p[0] += math::from_double<S>(dx);
    p[1] += math::from_double<S>(dy);
    p[2] += math::from_double<S>(dz);
  }
  /// Presses (or releases) the right pad at (x, y) with a click.
  void right_pad(double x, double y, bool pressed) {
    in.hands[1].pad = {math::from_double<S>(x), math::from_double<S>(y)};
    in.hands[1].pad_pressed = pressed;
  }
  void left_pad(double x, double y, bool pressed) {
    in.hands[0].pad = {math::from_double<S>(x), math::from_double<S>(y)};
    in.hands[0].pad_pressed = pressed;
  }
  void grip(std::size_t i, bool on) { in.hands[i].grip = on ? S(1) : S(0); }
  void trigger(std::size_t i, bool on) { in.hands[i].trigger = on ? S(1) : S(0); }
  /// One grip click (press one tick, release the next): toggles the clutch.
  void click_grip(std::size_t i) {
    grip(i, true);
    tick();
    grip(i, false);
    tick();
  }

  CoreT core;
  io::OperatorInput<S> in;
  io::RobotState<S> state;
  Output<S> last{};
};

}  // namespace teleop::control::testing
