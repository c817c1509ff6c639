#pragma once
// The operator-input packet (VR PC -> robot), version 2, 184 bytes: the authenticated header
// (flags bit 0: e-stop), the device, the head pose and both controllers, then the tag.
// Values travel as binary32 whatever the core's scalar; they are range-checked on the wire
// value (ranges.hpp). Layout table: docs/protocol.md.

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/protocol/authenticator.hpp"
#include "firmware/protocol/packet.hpp"
#include "firmware/protocol/ranges.hpp"

namespace teleop::protocol {

inline constexpr std::uint32_t kOperatorInputMagic = magic('T', 'O', 'P', 'I');
inline constexpr std::size_t kOperatorInputBytes = 184;
/// Header flags bit 0 of an operator packet: io::OperatorInput::estop.
inline constexpr std::uint8_t kFlagEstop = 1U << 0;

namespace detail {
inline constexpr std::size_t kOffDevice = kHeaderBytes;
inline constexpr std::size_t kOffHeadFlags = kHeaderBytes + 1;
inline constexpr std::size_t kOffReserved = kHeaderBytes + 2;
inline constexpr std::size_t kOffHeadPose = kHeaderBytes + 4;
inline constexpr std::size_t kOffHands = kHeaderBytes + 32;
inline constexpr std::size_t kHandBytes = 48;
inline constexpr std::size_t kPoseBytes = 28;
// Offsets inside one hand block.
inline constexpr std::size_t kHandGrip = 28;
inline constexpr std::size_t kHandTrigger = 32;
inline constexpr std::size_t kHandPad = 36;
inline constexpr std::size_t kHandButtons = 44;
inline constexpr std::size_t kHandReserved = 45;

inline constexpr std::uint8_t kBitTracked = 1U << 0;
inline constexpr std::uint8_t kBitMenu = 1U << 1;
inline constexpr std::uint8_t kBitPadPressed = 1U << 2;
inline constexpr std::uint8_t kHandButtonMask = kBitTracked | kBitMenu | kBitPadPressed;
static_assert(kOffHeadPose + kPoseBytes == kOffHands);
static_assert(kOffHands + 2 * kHandBytes + kTagBytes == kOperatorInputBytes);

inline bool analog_ok(float v) noexcept {
  return in_range(v, kMinAnalog, kMaxAnalog);
}
inline bool pad_ok(float v) noexcept {
  return in_range(v, -kMaxPadComponent, kMaxPadComponent);
}

template <class S>
bool pose_in_range(const math::PoseMsg<S>& p) noexcept {
  for (const S& x : p.position_m) {
    if (!in_range(wire(x), -kMaxPositionM, kMaxPositionM)) {
      return false;
    }
  }
  for (const S& q : p.orientation_wxyz) {
    if (!in_range(wire(q), -kMaxQuatComponent, kMaxQuatComponent)) {
      return false;
    }
  }
  return true;
}

template <class S>
void put_pose(std::span<std::uint8_t> b, std::size_t at, const math::PoseMsg<S>& p) noexcept {
  for (std::size_t i = 0; i < 3; ++i) {
    put_f32(b, at + 4 * i, wire(p.position_m[i]));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    put_f32(b, at + 12 + 4 * i, wire(p.orientation_wxyz[i]));
  }
}

// Converts only what passed its check (NaN into a fixed-point S is undefined).
template <class S>
bool get_pose(std::span<const std::uint8_t> b, std::size_t at, math::PoseMsg<S>& p) noexcept {
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const float v = get_f32(b, at + 4 * i);
    ok = ok && in_range(v, -kMaxPositionM, kMaxPositionM);
    p.position_m[i] = from_wire<S>(ok ? v : 0.0F);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const float v = get_f32(b, at + 12 + 4 * i);
    ok = ok && in_range(v, -kMaxQuatComponent, kMaxQuatComponent);
    p.orientation_wxyz[i] = from_wire<S>(ok ? v : 0.0F);
  }
  return ok;
}

template <class S>
bool hand_in_range(const io::ControllerInput<S>& h) noexcept {
  return pose_in_range(h.pose.pose) && analog_ok(wire(h.grip)) && analog_ok(wire(h.trigger)) &&
         pad_ok(wire(h.pad[0])) && pad_ok(wire(h.pad[1]));
}
}  // namespace detail

/// Encodes `in` under header `h` (its flags are replaced by in.estop) and tags it with
/// `auth`. kTooShort if out holds fewer than kOperatorInputBytes; kBadValue if a value is
/// NaN/Inf or out of range (ranges.hpp) or the device is unknown: a sender never emits a
/// packet the robot would reject. `in.sequence` does not travel (the counter replaces it).
template <class S, MessageAuthenticator A>
EncodeResult encode_operator_input(const io::OperatorInput<S>& in, Header h, const A& auth,
                                   std::span<std::uint8_t> out) noexcept {
  using namespace detail;
  if (out.size() < kOperatorInputBytes) {
    return {ProtocolStatus::kTooShort, 0};
  }
  const auto device = static_cast<std::uint8_t>(in.device);
  if (device > static_cast<std::uint8_t>(io::InputDevice::kQuest3) ||
      !pose_in_range(in.head.pose) || !hand_in_range(in.hands[0]) || !hand_in_range(in.hands[1])) {
    return {ProtocolStatus::kBadValue, 0};
  }
  h.flags = in.estop ? kFlagEstop : std::uint8_t{0};
  put_header(out, kOperatorInputMagic, kOperatorInputBytes, h);
  put_u8(out, kOffDevice, device);
  put_u8(out, kOffHeadFlags, in.head.tracked ? kBitTracked : std::uint8_t{0});
  put_u16(out, kOffReserved, 0);
  put_pose(out, kOffHeadPose, in.head.pose);
  for (std::size_t side = 0; side < 2; ++side) {
    const io::ControllerInput<S>& c = in.hands[side];
    const std::size_t at = kOffHands + side * kHandBytes;
    put_pose(out, at, c.pose.pose);
    put_f32(out, at + kHandGrip, wire(c.grip));
    put_f32(out, at + kHandTrigger, wire(c.trigger));
    put_f32(out, at + kHandPad, wire(c.pad[0]));
    put_f32(out, at + kHandPad + 4, wire(c.pad[1]));
    std::uint8_t buttons = 0;
    buttons |= c.pose.tracked ? kBitTracked : std::uint8_t{0};
    buttons |= c.menu ? kBitMenu : std::uint8_t{0};
    buttons |= c.pad_pressed ? kBitPadPressed : std::uint8_t{0};
    put_u8(out, at + kHandButtons, buttons);
    for (std::size_t i = 0; i < 3; ++i) {
      put_u8(out, at + kHandReserved + i, 0);
    }
  }
  const std::span<std::uint8_t> packet = out.first(kOperatorInputBytes);
  auth.tag(packet.first(kOperatorInputBytes - kTagBytes), packet.last<kTagBytes>());
  return {ProtocolStatus::kOk, kOperatorInputBytes};
}

/// Checks and converts the flags and payload of one whole operator packet whose frame
/// (check_frame) already passed: false (and `out` untouched) for a reserved flag bit, a
/// reserved byte or bit that is not zero, an unknown device or a value out of range. Does
/// not look at the tag or the header's session fields. `out.sequence` is left as is.
template <class S>
bool decode_operator_payload(std::span<const std::uint8_t> in, io::OperatorInput<S>& out) noexcept {
  using namespace detail;
  const std::uint8_t flags = get_u8(in, kOffFlags);
  const std::uint8_t device = get_u8(in, kOffDevice);
  const std::uint8_t head_flags = get_u8(in, kOffHeadFlags);
  if ((flags & ~kFlagEstop) != 0 || device > static_cast<std::uint8_t>(io::InputDevice::kQuest3) ||
      (head_flags & ~kBitTracked) != 0 || get_u16(in, kOffReserved) != 0) {
    return false;
  }
  io::OperatorInput<S> v;
  v.sequence = out.sequence;
  v.estop = (flags & kFlagEstop) != 0;
  v.device = static_cast<io::InputDevice>(device);
  v.head.tracked = (head_flags & kBitTracked) != 0;
  if (!get_pose(in, kOffHeadPose, v.head.pose)) {
    return false;
  }
  for (std::size_t side = 0; side < 2; ++side) {
    io::ControllerInput<S>& c = v.hands[side];
    const std::size_t at = kOffHands + side * kHandBytes;
    const float grip = get_f32(in, at + kHandGrip);
    const float trigger = get_f32(in, at + kHandTrigger);
    const float pad_x = get_f32(in, at + kHandPad);
    const float pad_y = get_f32(in, at + kHandPad + 4);
    const std::uint8_t buttons = get_u8(in, at + kHandButtons);
    bool ok = get_pose(in, at, c.pose.pose) && analog_ok(grip) && analog_ok(trigger) &&
              pad_ok(pad_x) && pad_ok(pad_y) && (buttons & ~kHandButtonMask) == 0;
    for (std::size_t i = 0; i < 3; ++i) {
      ok = ok && get_u8(in, at + kHandReserved + i) == 0;
    }
    if (!ok) {
      return false;
    }
    c.grip = from_wire<S>(grip);
    c.trigger = from_wire<S>(trigger);
    c.pad = {from_wire<S>(pad_x), from_wire<S>(pad_y)};
    c.pose.tracked = (buttons & kBitTracked) != 0;
    c.menu = (buttons & kBitMenu) != 0;
    c.pad_pressed = (buttons & kBitPadPressed) != 0;
  }
  out = v;
  return true;
}

}  // namespace teleop::protocol
