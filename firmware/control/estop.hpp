#pragma once
// The e-stop: a latched stop of everything, from the e-stop packet (OperatorInput::estop)
// or a controller gesture no normal use produces, held for `estop_hold_s`. While it is not
// clear the core holds the arms, head and torso, disengages the clutches and ramps the base
// to zero at its deceleration limit. When the request goes away it stays stopped
// (kReleased) until the operator confirms with both triggers held for `estop_confirm_s`,
// pressed after the release (a trigger held through the stop does not count).
// docs/safety.md.

#include <cstdint>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"

namespace teleop::control {

/// The device's stop gesture in a raw sample (the mapped buttons cannot tell a Quest stick
/// click from a deflection). Vive wands: both menu buttons; Quest 3: both thumbstick clicks
/// (the right controller has no menu button an application can read). Neither is part of
/// any other command held together: a single menu press homes one arm, a stick click does
/// nothing on a Quest.
template <class S>
bool estop_gesture(const io::OperatorInput<S>& in) noexcept {
  const auto& l = in.hands[0];
  const auto& r = in.hands[1];
  if (in.device == io::InputDevice::kQuest3) {
    return l.pad_pressed && r.pad_pressed;
  }
  return l.menu && r.menu;
}

struct EstopIn {
  bool packet = false;         ///< OperatorInput::estop in the latest sample
  bool gesture = false;        ///< estop_gesture() of the latest sample
  bool both_triggers = false;  ///< both triggers pressed (mapped)
  bool any_trigger = false;    ///< either trigger pressed (mapped)
  bool link_alive = false;     ///< a stale sample's gesture or confirm is not counted
};

struct EstopOut {
  io::EstopState state = io::EstopState::kClear;
  bool stopped = false;      ///< not kClear: hold everything, base to zero
  bool latched_now = false;  ///< this tick latched the stop
};

class Estop {
 public:
  /// `hold_ticks`: ticks the gesture must be held to latch; `confirm_ticks`: ticks both
  /// triggers must be held to clear (each at least 1).
  Estop(std::uint32_t hold_ticks, std::uint32_t confirm_ticks) noexcept
      : hold_(hold_ticks < 1U ? 1U : hold_ticks),
        confirm_(confirm_ticks < 1U ? 1U : confirm_ticks) {}

  EstopOut step(const EstopIn& in) noexcept {
    EstopOut out;
    const bool gesture = in.link_alive && in.gesture;
    gesture_ticks_ = !gesture ? 0U : (gesture_ticks_ < hold_ ? gesture_ticks_ + 1U : hold_);
    // The packet latches at once: it is the dedicated stop, never sent by accident.
    const bool request = in.packet || hold_ <= gesture_ticks_;
    if (request) {
      out.latched_now = state_ == io::EstopState::kClear;
      state_ = io::EstopState::kLatched;
      armed_ = false;
      confirm_ticks_ = 0;
    } else {
      if (state_ == io::EstopState::kLatched) {
        state_ = io::EstopState::kReleased;
      }
      if (state_ == io::EstopState::kReleased) {
        confirm(in);
      }
    }
    out.state = state_;
    out.stopped = state_ != io::EstopState::kClear;
    return out;
  }

  io::EstopState state() const noexcept { return state_; }

 private:
  /// Counts a press of both triggers begun, on a live link, after both were seen released
  /// in kReleased; any interruption starts the count again.
  void confirm(const EstopIn& in) noexcept {
    if (!in.link_alive || !in.both_triggers) {
      armed_ = armed_ || (in.link_alive && !in.any_trigger);
      confirm_ticks_ = 0;
      return;
    }
    if (!armed_) {
      return;
    }
    ++confirm_ticks_;
    if (confirm_ <= confirm_ticks_) {
      state_ = io::EstopState::kClear;
      confirm_ticks_ = 0;
      armed_ = false;
    }
  }

  std::uint32_t hold_, confirm_;
  io::EstopState state_ = io::EstopState::kClear;
  std::uint32_t gesture_ticks_ = 0;
  std::uint32_t confirm_ticks_ = 0;
  bool armed_ = false;  ///< both triggers seen released since the request went away
};

}  // namespace teleop::control
