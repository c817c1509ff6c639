#pragma once
// An arm's clutch as a pure state machine (Algorithm 1's engage/pause): toggle (each grip
// press flips engaged and paused, the paper's system) or hold (engaged only while the grip
// is held, a dead-man: after any pause the grip must be released and pressed again). Any
// pause is also forced by link loss, tracking loss and the menu button (which starts homing).

#include "firmware/control/control_params.hpp"

namespace teleop::control {

struct ClutchIn {
  bool link_alive = false;  ///< false: pause, and the buttons are not read
  bool tracked = false;     ///< the hand's pose is usable this tick (TrackingMonitor)
  bool grip = false;
  bool menu = false;
};

struct ClutchOut {
  bool engaged = false;       ///< engaged after this tick
  bool engaged_now = false;   ///< engaged this tick (the control origin resets)
  bool paused = false;        ///< a pause was applied this tick (whatever was under way stops)
  bool menu_pressed = false;  ///< the menu button's rising edge
};

class Clutch {
 public:
  explicit Clutch(ClutchMode mode) noexcept : hold_mode_(mode == ClutchMode::kHold) {}

  /// Paused; the button edges and the dead-man's release carry over.
  void reset() noexcept { engaged_ = false; }

  ClutchOut step(const ClutchIn& in) noexcept {
    ClutchOut out;
    if (!in.link_alive) {
      pause(out, true);  // the grip is not read: a dead-man held through the loss must be
                         // released before it engages again
      out.engaged = engaged_;
      return out;
    }
    const bool lost = !in.tracked;
    const bool was_engaged = engaged_;
    if (lost) {
      pause(out, in.grip);
    }
    if (in.menu && !prev_menu_) {
      out.menu_pressed = true;
      pause(out, in.grip);  // homing: the arm must not fight the operator
    }
    bool engage_now = false;
    if (hold_mode_) {
      if (!in.grip) {
        need_release_ = false;
      }
      const bool want = in.grip && !need_release_ && !lost;
      if (want && !engaged_) {
        engage_now = true;
      } else if (!want && engaged_) {
        pause(out, in.grip);
      }
    } else if (in.grip && !prev_grip_) {
      // The press toggles the state the tick began with: on an engaged arm it pauses, even
      // when the menu or a tracking loss paused it first in this tick.
      if (was_engaged) {
        pause(out, in.grip);
      } else if (!lost) {
        engage_now = true;
      }
    }
    if (engage_now) {
      engaged_ = true;
      out.engaged_now = true;
    }
    prev_grip_ = in.grip;
    prev_menu_ = in.menu;
    out.engaged = engaged_;
    return out;
  }

  bool engaged() const noexcept { return engaged_; }

 private:
  /// `grip_held`: the grip is (or may be) down, so the dead-man must see a release before
  /// it engages again; a pause caused by the release itself needs none.
  void pause(ClutchOut& out, bool grip_held) noexcept {
    if (engaged_ && hold_mode_ && grip_held) {
      need_release_ = true;
    }
    engaged_ = false;
    out.paused = true;
  }

  bool hold_mode_;
  bool engaged_ = false;
  bool need_release_ = false;  ///< hold mode: a held grip must be released first
  bool prev_grip_ = false;
  bool prev_menu_ = false;
};

}  // namespace teleop::control
