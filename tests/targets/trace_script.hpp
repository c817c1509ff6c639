#pragma once
// The scripted operator of the target trace: a deterministic session that exercises every
// part of a TIAGo tick (head tracking, both arms engaged and moving under IK, the gripper,
// a torso step, base driving, a 90 Hz rig sampled by the 500 Hz loop). Every value is
// computed in S from integers and from_double constants, so with the fixed-point scalar
// the input itself is bit-identical on every target; only the core's bits are under test.

#include <cstdint>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/profiles/profiles.hpp"
#include "tests/support/clear_scan.hpp"

namespace teleop::targets {

/// Ticks of one trace run (6 s at 500 Hz): the session, then the stress segment.
inline constexpr std::uint32_t kTraceTicks = 3000;
/// From this tick on the operator does what makes a tick expensive or a command unsafe
/// (docs/targets.md): the right hand reaches 1 m past the arm's reach and back (nearest
/// poses), the left hand swings a 25 cm circle at 3 m/s while twisting (far beyond the
/// joints' speed limits: the command lags and the solver searches), then sends an invalid
/// orientation (tracking loss), and its clutch is pressed again.
inline constexpr std::uint32_t kStressFromTick = 2000;

/// The robot at rest: arms at home, grippers open, head level, torso down, nothing in sight.
template <class S, class Profile = profiles::TiagoProfile>
io::RobotState<S> trace_initial_state() noexcept {
  io::RobotState<S> st{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < io::kArmJoints; ++j) {
      st.arm_q_rad[i][j] = math::from_double<S>(Profile::kSpec.home_q_rad[i][j]);
    }
    st.gripper_opening_m[i] = math::from_double<S>(Profile::kSpec.gripper.max_opening_m);
  }
  test_support::fill_clear_scan(st.scan);
  return st;
}

/// The operator: call as script(tick, in) to fill the sample the rig holds at that tick.
template <class S>
struct TraceScript {
  void operator()(std::uint32_t tick, io::OperatorInput<S>& in) const noexcept {
    using math::from_double;
    in = io::OperatorInput<S>{};
    in.device = io::InputDevice::kViveWand;
    // A new sample every 500/90 ticks: the core sees fresh and repeated samples.
    in.sequence = 1u + tick * 9u / 50u;

    // One slow cycle every 2 s drives every motion.
    const S phase =
        S(static_cast<int>(tick % 1000u)) * from_double<S>(2.0 * 3.14159265358979 / 1000.0);
    const S s1 = math::sin(phase);
    const S c1 = math::cos(phase);

    // Head: level at 1.6 m, yawing +-0.3 rad about the stage's up axis (y).
    const S half_yaw = from_double<S>(0.15) * s1;
    in.head.tracked = true;
    in.head.pose.position_m = {S(0), from_double<S>(1.6), S(0)};
    in.head.pose.orientation_wxyz = {math::cos(half_yaw), S(0), math::sin(half_yaw), S(0)};

    // Hands: in front at chest height, each tracing a 10 cm loop (mirrored), grips held
    // (clutch engaged) from tick 20 on, the right trigger closing the gripper for a while.
    const S r = from_double<S>(0.1);
    for (std::size_t i = 0; i < 2; ++i) {
      const S side = i == 0 ? from_double<S>(-1.0) : from_double<S>(1.0);
      io::ControllerInput<S>& h = in.hands[i];
      h.pose.tracked = true;
      h.pose.pose.position_m = {side * (from_double<S>(0.2) + r * s1),
                                from_double<S>(1.1) + r * (c1 - S(1)) * from_double<S>(0.5),
                                from_double<S>(-0.3) - r * s1 * s1};
      h.grip = 20 <= tick ? S(1) : S(0);
    }
    in.hands[1].trigger = (600 <= tick && tick < 900) ? S(1) : S(0);
    if (kStressFromTick <= tick) {
      stress(tick - kStressFromTick, in);
    }

    // Pads: a torso step up (right pad up, clicked), then the base forward (left pad)
    // while turning (right pad sideways).
    if (1000 <= tick && tick < 1100) {
      in.hands[1].pad = {S(0), from_double<S>(0.9)};
      in.hands[1].pad_pressed = true;
    }
    if (1200 <= tick && tick < 1700) {
      in.hands[0].pad = {S(0), from_double<S>(0.8)};
      in.hands[0].pad_pressed = true;
      in.hands[1].pad = {from_double<S>(0.9), S(0)};
      in.hands[1].pad_pressed = true;
    }
  }

  /// The stress segment (see kStressFromTick), k ticks into it.
  static void stress(std::uint32_t k, io::OperatorInput<S>& in) noexcept {
    using math::from_double;
    // Right: 3 mm a tick forward (OpenXR -z) for 400 ticks, held, then back.
    const std::uint32_t out = k < 400 ? k : (k < 600 ? 400 : (k < 1000 ? 1000 - k : 0));
    in.hands[1].pose.pose.position_m[2] -= from_double<S>(0.003) * S(static_cast<int>(out));
    // Left: a 25 cm circle every 250 ticks (3.1 m/s), twisting +-1 rad about its axis.
    if (k < 500) {
      const S a = S(static_cast<int>(k % 250u)) * from_double<S>(2.0 * 3.14159265358979 / 250.0);
      auto& p = in.hands[0].pose.pose;
      p.position_m[0] += from_double<S>(0.25) * (math::cos(a) - S(1));
      p.position_m[1] += from_double<S>(0.25) * math::sin(a);
      const S half = from_double<S>(0.5) * math::sin(a);
      p.orientation_wxyz = {math::cos(half), S(0), S(0), math::sin(half)};
    } else if (k < 600) {
      in.hands[0].pose.pose.orientation_wxyz = {S(0), S(0), S(0), S(0)};  // invalid
    } else if (k < 620) {
      in.hands[0].grip = S(0);  // released, then pressed again: engaged anew
    }
  }
};

}  // namespace teleop::targets
