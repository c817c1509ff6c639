#pragma once
// What the operator's VR rig delivers each sample, raw, in the OpenXR stage convention
// (right-handed, y up, -z forward; metres). Conversion to the robot's REP-103 frames and the
// device mapping (Vive touchpad clicks, Quest thumbsticks and analog thresholds) happen in
// the core (firmware/control/input_mapping.hpp), in one place.

#include <array>
#include <cstdint>

#include "firmware/math/pose.hpp"

namespace teleop::io {

/// Which controller family produced the sample: selects the device mapping.
enum class InputDevice : std::uint8_t {
  kViveWand = 0,  ///< touchpads with click, binary grip, binary trigger
  kQuest3 = 1,    ///< thumbsticks (no click needed), analog grip and trigger
};

/// One tracked pose in the OpenXR stage frame.
template <class S>
struct TrackedPose {
  math::PoseMsg<S> pose;  ///< position [m], orientation (w, x, y, z), OpenXR stage frame
  bool tracked = false;   ///< the runtime reports a valid pose this sample
};

/// One hand controller.
template <class S>
struct ControllerInput {
  TrackedPose<S> pose;
  S grip = S(0);             ///< [0, 1]: binary devices give 0 or 1
  S trigger = S(0);          ///< [0, 1]
  bool menu = false;         ///< menu button held
  std::array<S, 2> pad{};    ///< touchpad / thumbstick position [-1, 1]: x right, y up
  bool pad_pressed = false;  ///< touchpad clicked (Vive); ignored for thumbsticks
};

/// A whole operator sample. `sequence` increases by one for each new sample from the rig;
/// the core counts ticks since it last changed to detect a stale link (no clock needed).
template <class S>
struct OperatorInput {
  std::uint32_t sequence = 0;
  InputDevice device = InputDevice::kViveWand;
  TrackedPose<S> head;
  std::array<ControllerInput<S>, 2> hands{};  ///< [0] left, [1] right
  /// Stop everything now (the operator side's e-stop packet, or the onboard program's
  /// SIGINT): the core latches its e-stop. docs/safety.md.
  bool estop = false;
};

}  // namespace teleop::io
