#pragma once
// Sample messages shared by the protocol tests: every field set to a distinct value that a
// binary32 holds exactly, so double round trips compare with ==.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/packet.hpp"

namespace teleop::protocol::testing {

template <class S>
io::OperatorInput<S> sample_input() {
  io::OperatorInput<S> in;
  in.sequence = 0xA1B2C3D4U;
  in.device = io::InputDevice::kQuest3;
  in.head.tracked = true;
  in.head.pose.position_m = {S(0.25), S(1.625), S(-0.5)};
  in.head.pose.orientation_wxyz = {S(0.5), S(-0.5), S(0.5), S(0.5)};
  for (int side = 0; side < 2; ++side) {
    auto& h = in.hands[static_cast<std::size_t>(side)];
    const S k = S(side + 1);
    h.pose.tracked = side == 0;
    h.pose.pose.position_m = {S(0.125) * k, S(1.0), S(-0.375) * k};
    h.pose.pose.orientation_wxyz = {S(0.0), S(1.0), S(0.0), S(0.0)};
    h.grip = side == 0 ? S(1) : S(0.5);
    h.trigger = S(0.25) * k;
    h.menu = side == 1;
    h.pad = {S(-0.75), S(0.875) * (side == 0 ? S(1) : S(-1))};
    h.pad_pressed = side == 0;
  }
  return in;
}

template <class S>
io::Status<S> sample_status() {
  io::Status<S> s;
  s.tick = 123456789U;
  s.arms[0] = {true, false, true, false, S(0.625), 2};
  s.arms[1] = {false, true, false, true, S(0.75), 5};
  s.torso_lift_m = S(0.25);
  s.torso_fraction = S(0.71875);
  s.damping_active = true;
  s.minimap.count = 5;
  for (std::size_t i = 0; i < s.minimap.count; ++i) {
    s.minimap.points_m[i] = {S(0.5) * S(static_cast<int>(i)), S(-1.25)};
  }
  s.minimap.min_distance_m = S(0.0625);
  s.minimap.proximity = io::Proximity::kRed;
  s.has_time_limit = true;
  s.remaining_s = S(287.5);
  s.limits_hit = io::kLimitHeadPan | io::kLimitLeftArmExtension;
  s.input_flags = io::kInputInvalidPads;
  s.estop = io::EstopState::kReleased;
  s.guard_active = true;
  return s;
}

/// The pre-shared key of the tests and of the example in docs/protocol.md: bytes 0..31.
inline std::array<std::uint8_t, 32> test_key() {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(i);
  }
  return k;
}

/// Rewrites the tag of a whole packet after a deliberate edit, so the edit reaches the
/// checks behind the tag (as a key holder could do; a forger cannot).
template <class A>
void retag(std::span<std::uint8_t> packet, const A& auth) {
  auth.tag(packet.first(packet.size() - kTagBytes), packet.last<kTagBytes>());
}

}  // namespace teleop::protocol::testing
