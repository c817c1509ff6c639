#pragma once
// The operator-input packet (VR PC -> robot), version 1, 144 bytes: the header's sequence is
// OperatorInput::sequence, then the device, the head pose and both controllers. Values travel
// as binary32 whatever the core's scalar; they are range-checked on the wire value.
// Layout table: docs/protocol.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/protocol/packet.hpp"

namespace teleop::protocol {

inline constexpr std::uint32_t kOperatorInputMagic = magic('T', 'O', 'P', 'I');
inline constexpr std::size_t kOperatorInputBytes = 144;

/// Largest |position component| accepted [m]: a VR stage is a few metres across.
inline constexpr float kMaxPositionM = 100.0F;
/// Largest |quaternion component| accepted: unit quaternions plus rounding. A non-unit
/// quaternion inside this bound passes, so the core raises its own invalid-pose flag.
inline constexpr float kMaxQuatComponent = 1.01F;

namespace detail {
inline constexpr std::size_t kOffDevice = 12;
inline constexpr std::size_t kOffHeadFlags = 13;
inline constexpr std::size_t kOffReserved = 14;
inline constexpr std::size_t kOffHeadPose = 16;
inline constexpr std::size_t kOffHands = 44;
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
static_assert(kOffHands + 2 * kHandBytes + kCrcBytes == kOperatorInputBytes);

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
  return pose_in_range(h.pose.pose) && in_range(wire(h.grip), 0.0F, 1.0F) &&
         in_range(wire(h.trigger), 0.0F, 1.0F) && in_range(wire(h.pad[0]), -1.0F, 1.0F) &&
         in_range(wire(h.pad[1]), -1.0F, 1.0F);
}
}  // namespace detail

/// Encodes `in` into `out`. kTooShort if out holds fewer than kOperatorInputBytes; kBadValue
/// if a value is NaN/Inf or out of range (grip, trigger in [0, 1], pads in [-1, 1], positions
/// within kMaxPositionM, quaternion components within kMaxQuatComponent) or the device is
/// unknown: a sender never emits a packet the robot would reject.
template <class S>
EncodeResult encode(const io::OperatorInput<S>& in, std::span<std::uint8_t> out) noexcept {
  using namespace detail;
  if (out.size() < kOperatorInputBytes) {
    return {ProtocolStatus::kTooShort, 0};
  }
  const auto device = static_cast<std::uint8_t>(in.device);
  if (device > static_cast<std::uint8_t>(io::InputDevice::kQuest3) ||
      !pose_in_range(in.head.pose) || !hand_in_range(in.hands[0]) || !hand_in_range(in.hands[1])) {
    return {ProtocolStatus::kBadValue, 0};
  }
  put_header(out, kOperatorInputMagic, kOperatorInputBytes, in.sequence);
  put_u8(out, kOffDevice, device);
  put_u8(out, kOffHeadFlags, in.head.tracked ? kBitTracked : std::uint8_t{0});
  put_u16(out, kOffReserved, 0);
  put_pose(out, kOffHeadPose, in.head.pose);
  for (std::size_t side = 0; side < 2; ++side) {
    const io::ControllerInput<S>& h = in.hands[side];
    const std::size_t at = kOffHands + side * kHandBytes;
    put_pose(out, at, h.pose.pose);
    put_f32(out, at + kHandGrip, wire(h.grip));
    put_f32(out, at + kHandTrigger, wire(h.trigger));
    put_f32(out, at + kHandPad, wire(h.pad[0]));
    put_f32(out, at + kHandPad + 4, wire(h.pad[1]));
    std::uint8_t buttons = 0;
    buttons |= h.pose.tracked ? kBitTracked : std::uint8_t{0};
    buttons |= h.menu ? kBitMenu : std::uint8_t{0};
    buttons |= h.pad_pressed ? kBitPadPressed : std::uint8_t{0};
    put_u8(out, at + kHandButtons, buttons);
    for (std::size_t i = 0; i < 3; ++i) {
      put_u8(out, at + kHandReserved + i, 0);
    }
  }
  put_crc(out, kOperatorInputBytes);
  return {ProtocolStatus::kOk, kOperatorInputBytes};
}

/// Decodes one operator-input datagram (exactly one packet). See ProtocolStatus for the
/// order of checks; kBadValue for the ranges of encode(), an unknown device or a reserved
/// bit or byte that is not zero.
template <class S>
DecodeResult<io::OperatorInput<S>> decode_operator_input(
    std::span<const std::uint8_t> in) noexcept {
  using namespace detail;
  DecodeResult<io::OperatorInput<S>> r;
  r.status = check_frame(in, kOperatorInputMagic, kOperatorInputBytes);
  if (r.status != ProtocolStatus::kOk) {
    return r;
  }
  io::OperatorInput<S> v;
  v.sequence = get_u32(in, kOffSequence);
  const std::uint8_t device = get_u8(in, kOffDevice);
  const std::uint8_t head_flags = get_u8(in, kOffHeadFlags);
  bool ok = device <= static_cast<std::uint8_t>(io::InputDevice::kQuest3) &&
            (head_flags & ~kBitTracked) == 0 && get_u16(in, kOffReserved) == 0;
  v.device = ok ? static_cast<io::InputDevice>(device) : io::InputDevice::kViveWand;
  v.head.tracked = (head_flags & kBitTracked) != 0;
  ok = get_pose(in, kOffHeadPose, v.head.pose) && ok;
  for (std::size_t side = 0; side < 2 && ok; ++side) {
    io::ControllerInput<S>& h = v.hands[side];
    const std::size_t at = kOffHands + side * kHandBytes;
    ok = get_pose(in, at, h.pose.pose);
    const float grip = get_f32(in, at + kHandGrip);
    const float trigger = get_f32(in, at + kHandTrigger);
    const float pad_x = get_f32(in, at + kHandPad);
    const float pad_y = get_f32(in, at + kHandPad + 4);
    ok = ok && in_range(grip, 0.0F, 1.0F) && in_range(trigger, 0.0F, 1.0F) &&
         in_range(pad_x, -1.0F, 1.0F) && in_range(pad_y, -1.0F, 1.0F);
    const std::uint8_t buttons = get_u8(in, at + kHandButtons);
    ok = ok && (buttons & ~kHandButtonMask) == 0;
    for (std::size_t i = 0; i < 3; ++i) {
      ok = ok && get_u8(in, at + kHandReserved + i) == 0;
    }
    if (!ok) {
      break;  // convert nothing that failed its check (NaN into a fixed-point S is UB)
    }
    h.grip = from_wire<S>(grip);
    h.trigger = from_wire<S>(trigger);
    h.pad = {from_wire<S>(pad_x), from_wire<S>(pad_y)};
    h.pose.tracked = (buttons & kBitTracked) != 0;
    h.menu = (buttons & kBitMenu) != 0;
    h.pad_pressed = (buttons & kBitPadPressed) != 0;
  }
  if (!ok) {
    r.status = ProtocolStatus::kBadValue;
    return r;
  }
  r.value = v;
  return r;
}

}  // namespace teleop::protocol
