#pragma once
// The one place where raw VR input becomes the core's input: OpenXR stage frame (x right,
// y up, -z forward) to REP-103 (x forward, y left, z up), validation of every field, and
// the device mapping (Vive wands: clicks and binary buttons; Quest 3: thumbsticks and
// analog grip/trigger with thresholds and hysteresis). Both devices produce the same
// MappedInput, so nothing downstream knows which device is in use.

#include <array>

#include "firmware/control/control_params.hpp"
#include "firmware/io/operator_input.hpp"
#include "firmware/math/pose.hpp"

namespace teleop::control {

/// One tracked pose after conversion: in the REP-103 stage frame, which the loop identifies
/// with the robot's base frame (docs/control-loop.md, "frames").
template <class S>
struct MappedPose {
  math::Pose<S> pose;    ///< rotation maps body (x forward) to stage; translation [m]
  bool valid = false;    ///< all fields finite and the quaternion unit within tolerance
  bool tracked = false;  ///< the runtime reported the pose as tracked
  bool usable() const noexcept { return valid && tracked; }
};

/// One hand after the device mapping. Buttons are debounced booleans; when a raw value is
/// invalid they keep their previous state (buttons_valid = false tells the caller).
template <class S>
struct MappedHand {
  MappedPose<S> pose;
  bool grip = false;
  bool trigger = false;
  bool menu = false;
  std::array<S, 2> pad{};     ///< [-1, 1]: x right, y up (0 when invalid)
  bool pad_pressed = false;   ///< Vive: clicked; Quest: deflected past the press threshold
  bool pad_drives = false;    ///< this pad may drive the base (Vive: click if required)
  bool buttons_valid = true;  ///< grip, trigger and pad finite and in range
};

template <class S>
struct MappedInput {
  MappedPose<S> head;
  std::array<MappedHand<S>, 2> hands{};  ///< [0] left, [1] right
};

/// The fixed change of axes from OpenXR to REP-103: x_rep = -z_xr, y_rep = -x_xr, z_rep = y_xr.
template <class S>
math::Mat3<S> openxr_to_rep103_axes() noexcept {
  math::Mat3<S> c;
  c << S(0), S(0), S(-1), S(-1), S(0), S(0), S(0), S(1), S(0);
  return c;
}

/// Converts a valid OpenXR pose: p' = C p and R' = C R C^T, so that a device at rest
/// (looking along -z in OpenXR) looks along +x in REP-103 with identity rotation.
template <class S>
math::Pose<S> openxr_to_rep103(const math::PoseMsg<S>& m) noexcept {
  const math::Mat3<S> c = openxr_to_rep103_axes<S>();
  const auto q = math::normalized(m.orientation_wxyz);
  const math::Mat3<S> r = math::quat_to_matrix(q[0], q[1], q[2], q[3]);
  const math::Vec3<S> p(m.position_m[0], m.position_m[1], m.position_m[2]);
  return math::Pose<S>{c * r * c.transpose(), c * p};
}

/// True when every field is finite and the quaternion's norm is 1 within `tol`.
template <class S>
bool pose_msg_valid(const math::PoseMsg<S>& m, S tol) noexcept {
  for (const S v : m.position_m) {
    if (!math::isfinite(v)) {
      return false;
    }
  }
  for (const S v : m.orientation_wxyz) {
    if (!math::isfinite(v)) {
      return false;
    }
  }
  return math::is_unit_quaternion(m.orientation_wxyz, tol);
}

/// A threshold with hysteresis: on above `on`, off below `off`, else unchanged.
template <class S>
bool hysteresis(bool state, S value, S on, S off) noexcept {
  if (state) {
    return !(value < off);
  }
  return on < value;
}

/// Maps a raw sample each tick. Holds the hysteresis state of both hands.
template <class S>
class InputMapper {
 public:
  explicit InputMapper(const ControlParams& p) noexcept
      : analog_on_(math::from_double<S>(p.analog_press_on)),
        analog_off_(math::from_double<S>(p.analog_press_off)),
        stick_on_(math::from_double<S>(p.stick_press_on)),
        stick_off_(math::from_double<S>(p.stick_press_off)),
        binary_(math::from_double<S>(p.binary_threshold)),
        quat_tol_(math::from_double<S>(p.quaternion_tolerance)),
        vive_needs_click_(p.vive_base_pad_needs_click) {}

  MappedInput<S> step(const io::OperatorInput<S>& in) noexcept {
    MappedInput<S> out;
    out.head = map_pose(in.head);
    for (std::size_t i = 0; i < 2; ++i) {
      out.hands[i] = map_hand(in.hands[i], in.device, state_[i]);
    }
    return out;
  }

 private:
  struct HandState {
    bool grip = false;
    bool trigger = false;
    bool pad = false;
  };

  MappedPose<S> map_pose(const io::TrackedPose<S>& t) const noexcept {
    MappedPose<S> m;
    m.valid = pose_msg_valid(t.pose, quat_tol_);
    m.tracked = t.tracked;
    if (m.valid) {
      m.pose = openxr_to_rep103(t.pose);
    }
    return m;
  }

  static bool in_range(S v, S lo, S hi) noexcept {
    return math::isfinite(v) && !(v < lo) && !(hi < v);
  }

  MappedHand<S> map_hand(const io::ControllerInput<S>& c, io::InputDevice device,
                         HandState& st) const noexcept {
    MappedHand<S> h;
    h.pose = map_pose(c.pose);
    h.menu = c.menu;
    // A little slack on the pad's unit square: runtimes overshoot by rounding.
    const S slack = math::from_double<S>(1.05);
    h.buttons_valid = in_range(c.grip, S(0), S(1)) && in_range(c.trigger, S(0), S(1)) &&
                      in_range(c.pad[0], -slack, slack) && in_range(c.pad[1], -slack, slack);
    if (!h.buttons_valid) {
      h.grip = st.grip;
      h.trigger = st.trigger;
      h.pad_pressed = false;
      return h;
    }
    h.pad = c.pad;
    if (device == io::InputDevice::kQuest3) {
      st.grip = hysteresis(st.grip, c.grip, analog_on_, analog_off_);
      st.trigger = hysteresis(st.trigger, c.trigger, analog_on_, analog_off_);
      const S r = math::safe_sqrt(c.pad[0] * c.pad[0] + c.pad[1] * c.pad[1]);
      st.pad = hysteresis(st.pad, r, stick_on_, stick_off_);
      h.pad_drives = true;  // a thumbstick rests at 0; M_pad's dead zone does the rest
    } else {
      st.grip = binary_ < c.grip;
      st.trigger = binary_ < c.trigger;
      st.pad = c.pad_pressed;
      h.pad_drives = vive_needs_click_ ? c.pad_pressed : true;
    }
    h.grip = st.grip;
    h.trigger = st.trigger;
    h.pad_pressed = st.pad;
    return h;
  }

  S analog_on_, analog_off_, stick_on_, stick_off_, binary_, quat_tol_;
  bool vive_needs_click_;
  std::array<HandState, 2> state_{};
};

}  // namespace teleop::control
