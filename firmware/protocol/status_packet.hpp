#pragma once
// The status packet (robot -> operator), version 2, 684 bytes: the authenticated header
// (session = the robot's nonce, peer = the operator session it answers), then the robot's
// tick and every field of io::Status the GUI shows, then the tag. Mini-map points past
// `count` travel as zeros and decode as zeros, so the packet is a pure function of what the
// GUI may show. Layout table: docs/protocol.md.

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/status.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/protocol/authenticator.hpp"
#include "firmware/protocol/packet.hpp"
#include "firmware/protocol/ranges.hpp"

namespace teleop::protocol {

inline constexpr std::uint32_t kStatusMagic = magic('T', 'O', 'P', 'S');
inline constexpr std::size_t kStatusBytes = 684;

namespace status_detail {
inline constexpr std::size_t kOffTick = kHeaderBytes;
inline constexpr std::size_t kOffArms = kHeaderBytes + 4;
inline constexpr std::size_t kArmBytes = 8;
inline constexpr std::size_t kOffTorsoLift = kHeaderBytes + 20;
inline constexpr std::size_t kOffTorsoFraction = kHeaderBytes + 24;
inline constexpr std::size_t kOffRemaining = kHeaderBytes + 28;
inline constexpr std::size_t kOffLimits = kHeaderBytes + 32;
inline constexpr std::size_t kOffInputFlags = kHeaderBytes + 36;
inline constexpr std::size_t kOffStatusFlags = kHeaderBytes + 40;
inline constexpr std::size_t kOffProximity = kHeaderBytes + 41;
inline constexpr std::size_t kOffCount = kHeaderBytes + 42;
inline constexpr std::size_t kOffEstop = kHeaderBytes + 44;
inline constexpr std::size_t kOffReserved = kHeaderBytes + 45;  // 3 bytes
inline constexpr std::size_t kOffMinDistance = kHeaderBytes + 48;
inline constexpr std::size_t kOffPoints = kHeaderBytes + 52;
static_assert(kOffArms + 2 * kArmBytes == kOffTorsoLift);
static_assert(kOffPoints + io::kMiniMapPoints * 8 + kTagBytes == kStatusBytes);

inline constexpr std::uint8_t kArmEngaged = 1U << 0;
inline constexpr std::uint8_t kArmHoming = 1U << 1;
inline constexpr std::uint8_t kArmGripperClosed = 1U << 2;
inline constexpr std::uint8_t kArmExtensionWarning = 1U << 3;
inline constexpr std::uint8_t kArmMask = 0x0FU;
inline constexpr std::uint8_t kDamping = 1U << 0;
inline constexpr std::uint8_t kHasTimeLimit = 1U << 1;
inline constexpr std::uint8_t kGuardActive = 1U << 2;
inline constexpr std::uint8_t kFlagsMask = 0x07U;

inline bool magnitude_ok(float v) noexcept {
  return in_range(v, -kMaxStatusMagnitude, kMaxStatusMagnitude);
}

inline bool estop_ok(std::uint8_t v) noexcept {
  return v <= static_cast<std::uint8_t>(io::EstopState::kReleased);
}

template <class S>
bool status_in_range(const io::Status<S>& s) noexcept {
  bool ok = s.minimap.count <= io::kMiniMapPoints &&
            static_cast<std::uint8_t>(s.minimap.proximity) <=
                static_cast<std::uint8_t>(io::Proximity::kNoScan) &&
            estop_ok(static_cast<std::uint8_t>(s.estop)) && magnitude_ok(wire(s.torso_lift_m)) &&
            in_range(wire(s.torso_fraction), 0.0F, 1.0F) &&
            in_range(wire(s.remaining_s), 0.0F, kMaxStatusMagnitude) &&
            magnitude_ok(wire(s.minimap.min_distance_m));
  for (const io::ArmStatus<S>& a : s.arms) {
    ok = ok && magnitude_ok(wire(a.extension_m));
  }
  for (std::size_t i = 0; ok && i < s.minimap.count; ++i) {
    ok = magnitude_ok(wire(s.minimap.points_m[i][0])) &&
         magnitude_ok(wire(s.minimap.points_m[i][1]));
  }
  return ok;
}
}  // namespace status_detail

/// Encodes `s` under header `h` (flags are reserved: written 0) and tags it with `auth`.
/// kTooShort if out holds fewer than kStatusBytes; kBadValue if a value is NaN/Inf, a
/// magnitude exceeds kMaxStatusMagnitude, torso_fraction is outside [0, 1], remaining_s is
/// negative, the mini-map count exceeds kMiniMapPoints, or the proximity or e-stop state is
/// unknown.
template <class S, MessageAuthenticator A>
EncodeResult encode_status(const io::Status<S>& s, Header h, const A& auth,
                           std::span<std::uint8_t> out) noexcept {
  using namespace status_detail;
  if (out.size() < kStatusBytes) {
    return {ProtocolStatus::kTooShort, 0};
  }
  if (!status_in_range(s)) {
    return {ProtocolStatus::kBadValue, 0};
  }
  h.flags = 0;
  put_header(out, kStatusMagic, kStatusBytes, h);
  put_u32(out, kOffTick, s.tick);
  for (std::size_t side = 0; side < 2; ++side) {
    const io::ArmStatus<S>& a = s.arms[side];
    const std::size_t at = kOffArms + side * kArmBytes;
    std::uint8_t flags = 0;
    flags |= a.engaged ? kArmEngaged : std::uint8_t{0};
    flags |= a.homing ? kArmHoming : std::uint8_t{0};
    flags |= a.gripper_closed ? kArmGripperClosed : std::uint8_t{0};
    flags |= a.extension_warning ? kArmExtensionWarning : std::uint8_t{0};
    put_u8(out, at, flags);
    put_u8(out, at + 1, a.ik_status);
    put_u16(out, at + 2, 0);
    put_f32(out, at + 4, wire(a.extension_m));
  }
  put_f32(out, kOffTorsoLift, wire(s.torso_lift_m));
  put_f32(out, kOffTorsoFraction, wire(s.torso_fraction));
  put_f32(out, kOffRemaining, wire(s.remaining_s));
  put_u32(out, kOffLimits, s.limits_hit);
  put_u32(out, kOffInputFlags, s.input_flags);
  std::uint8_t flags = 0;
  flags |= s.damping_active ? kDamping : std::uint8_t{0};
  flags |= s.has_time_limit ? kHasTimeLimit : std::uint8_t{0};
  flags |= s.guard_active ? kGuardActive : std::uint8_t{0};
  put_u8(out, kOffStatusFlags, flags);
  put_u8(out, kOffProximity, static_cast<std::uint8_t>(s.minimap.proximity));
  put_u16(out, kOffCount, s.minimap.count);
  put_u8(out, kOffEstop, static_cast<std::uint8_t>(s.estop));
  for (std::size_t i = 0; i < 3; ++i) {
    put_u8(out, kOffReserved + i, 0);
  }
  put_f32(out, kOffMinDistance, wire(s.minimap.min_distance_m));
  for (std::size_t i = 0; i < io::kMiniMapPoints; ++i) {
    const bool used = i < s.minimap.count;
    put_f32(out, kOffPoints + 8 * i, used ? wire(s.minimap.points_m[i][0]) : 0.0F);
    put_f32(out, kOffPoints + 8 * i + 4, used ? wire(s.minimap.points_m[i][1]) : 0.0F);
  }
  const std::span<std::uint8_t> packet = out.first(kStatusBytes);
  auth.tag(packet.first(kStatusBytes - kTagBytes), packet.last<kTagBytes>());
  return {ProtocolStatus::kOk, kStatusBytes};
}

/// Checks and converts the payload of one whole status packet whose frame already passed:
/// false (and `out` untouched) for the ranges of encode_status(), a header flag, or a
/// reserved bit or byte that is not zero. Does not look at the tag.
template <class S>
bool decode_status_payload(std::span<const std::uint8_t> in, io::Status<S>& out) noexcept {
  using namespace status_detail;
  const std::uint8_t flags = get_u8(in, kOffStatusFlags);
  const std::uint8_t proximity = get_u8(in, kOffProximity);
  const std::uint16_t count = get_u16(in, kOffCount);
  const std::uint8_t estop = get_u8(in, kOffEstop);
  const float lift = get_f32(in, kOffTorsoLift);
  const float fraction = get_f32(in, kOffTorsoFraction);
  const float remaining = get_f32(in, kOffRemaining);
  const float min_distance = get_f32(in, kOffMinDistance);
  bool ok = get_u8(in, kOffFlags) == 0 && (flags & ~kFlagsMask) == 0 &&
            proximity <= static_cast<std::uint8_t>(io::Proximity::kNoScan) &&
            count <= io::kMiniMapPoints && estop_ok(estop) && magnitude_ok(lift) &&
            in_range(fraction, 0.0F, 1.0F) && in_range(remaining, 0.0F, kMaxStatusMagnitude) &&
            magnitude_ok(min_distance);
  for (std::size_t i = 0; ok && i < 3; ++i) {
    ok = get_u8(in, kOffReserved + i) == 0;
  }
  for (std::size_t side = 0; ok && side < 2; ++side) {
    const std::size_t at = kOffArms + side * kArmBytes;
    ok = (get_u8(in, at) & ~kArmMask) == 0 && get_u16(in, at + 2) == 0 &&
         magnitude_ok(get_f32(in, at + 4));
  }
  for (std::size_t i = 0; ok && i < io::kMiniMapPoints; ++i) {
    const std::size_t at = kOffPoints + 8 * i;
    // Unused points must be the bytes encode() writes: all zero bits (-0.0 == 0.0F would
    // pass a float comparison, and two datagrams would then mean one status).
    ok = i < count ? magnitude_ok(get_f32(in, at)) && magnitude_ok(get_f32(in, at + 4))
                   : get_u32(in, at) == 0 && get_u32(in, at + 4) == 0;
  }
  if (!ok) {
    return false;
  }
  io::Status<S> s;
  s.tick = get_u32(in, kOffTick);
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t at = kOffArms + side * kArmBytes;
    const std::uint8_t arm = get_u8(in, at);
    io::ArmStatus<S>& a = s.arms[side];
    a.engaged = (arm & kArmEngaged) != 0;
    a.homing = (arm & kArmHoming) != 0;
    a.gripper_closed = (arm & kArmGripperClosed) != 0;
    a.extension_warning = (arm & kArmExtensionWarning) != 0;
    a.ik_status = get_u8(in, at + 1);
    a.extension_m = from_wire<S>(get_f32(in, at + 4));
  }
  s.torso_lift_m = from_wire<S>(lift);
  s.torso_fraction = from_wire<S>(fraction);
  s.remaining_s = from_wire<S>(remaining);
  s.limits_hit = get_u32(in, kOffLimits);
  s.input_flags = get_u32(in, kOffInputFlags);
  s.damping_active = (flags & kDamping) != 0;
  s.has_time_limit = (flags & kHasTimeLimit) != 0;
  s.guard_active = (flags & kGuardActive) != 0;
  s.estop = static_cast<io::EstopState>(estop);
  s.minimap.proximity = static_cast<io::Proximity>(proximity);
  s.minimap.count = count;
  s.minimap.min_distance_m = from_wire<S>(min_distance);
  for (std::size_t i = 0; i < count; ++i) {
    s.minimap.points_m[i] = {from_wire<S>(get_f32(in, kOffPoints + 8 * i)),
                             from_wire<S>(get_f32(in, kOffPoints + 8 * i + 4))};
  }
  out = s;
  return true;
}

}  // namespace teleop::protocol
