#pragma once
// The value ranges both packets accept, public in one place: the encoders and decoders apply
// them, and the simulator's CSV reader uses the same constants, so a recorded sample is
// valid exactly when the link would carry it.

namespace teleop::protocol {

/// Largest |position component| accepted [m]: a VR stage is a few metres across.
inline constexpr float kMaxPositionM = 100.0F;
/// Largest |quaternion component| accepted: unit quaternions plus rounding. A non-unit
/// quaternion inside this bound passes, so the core raises its own invalid-pose flag.
inline constexpr float kMaxQuatComponent = 1.01F;
/// Grip and trigger range [1].
inline constexpr float kMinAnalog = 0.0F;
inline constexpr float kMaxAnalog = 1.0F;
/// Touchpad / thumbstick component range [1].
inline constexpr float kMaxPadComponent = 1.0F;

/// Largest |value| accepted for lengths, distances and times in a status [m or s]: far
/// above any real one, well inside a Q16.16's range.
inline constexpr float kMaxStatusMagnitude = 10000.0F;

}  // namespace teleop::protocol
