#pragma once
// Torso (constrained): each up/down press on the right pad moves the height target by
// Delta z, clamped to [T_min, T_max]; the command follows the target under the lift's
// speed limit. The target is kept as an anchor plus an integer step count, so that n
// presses move it by exactly n * Delta z (no accumulated rounding): 3 up, 1 down = 2 steps.

#include <cstdint>

#include "firmware/control/pad_mapping.hpp"
#include "firmware/io/status.hpp"
#include "firmware/math/rounding.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::control {

template <class S>
struct TorsoIn {
  PadDirection right_pad = PadDirection::kNone;
  bool usable = false;  ///< link alive and pad values valid: otherwise no new edge is read
  bool stop = false;    ///< link lost (or pads invalid too long): hold command and target
};

template <class S>
struct TorsoOut {
  S lift_m = S(0);    ///< commanded lift [m]
  S target_m = S(0);  ///< the operator's height target T_z [m], which the command follows
  std::uint32_t limits = 0;
};

template <class S>
class TorsoController {
 public:
  TorsoController(const robots::TorsoSpec& spec, double step_m, double repeat_interval_s,
                  double period_s) noexcept
      : has_lift_(spec.has_lift),
        lo_(math::from_double<S>(spec.lift_min_m)),
        hi_(math::from_double<S>(spec.lift_max_m)),
        step_(math::from_double<S>(step_m)),
        max_step_(math::from_double<S>(spec.max_speed_mps * period_s)),
        repeat_ticks_(repeat_interval_s > 0.0 ? math::round_to_u32(repeat_interval_s / period_s)
                                              : 0U) {}

  void reset(S measured_lift_m) noexcept {
    cmd_ = has_lift_ ? math::clamp(measured_lift_m, lo_, hi_) : S(0);
    anchor_ = cmd_;
    steps_ = 0;
  }

  TorsoOut<S> step(const TorsoIn<S>& in) noexcept {
    TorsoOut<S> out;
    if (in.stop) {
      // The lift stops where it is and the target with it, so that a link that comes back
      // does not resume a ramp the operator no longer supervises.
      anchor_ = cmd_;
      steps_ = 0;
      held_ = 0;
      out.lift_m = cmd_;
      out.target_m = cmd_;
      return out;
    }
    if (has_lift_ && in.usable) {
      const bool vertical =
          in.right_pad == PadDirection::kUp || in.right_pad == PadDirection::kDown;
      bool fire = false;
      if (vertical && in.right_pad != prev_) {
        fire = true;  // an edge: a new press (or a slide from another direction)
        held_ = 0;
      } else if (vertical && repeat_ticks_ > 0U) {
        ++held_;
        if (held_ >= repeat_ticks_) {
          fire = true;
          held_ = 0;
        }
      }
      if (fire) {
        steps_ += in.right_pad == PadDirection::kUp ? 1 : -1;
        const S t = target();
        if (t < lo_ || hi_ < t) {
          // Re-anchor at the limit so that the next press in the other direction moves
          // exactly one step away from it.
          anchor_ = math::clamp(t, lo_, hi_);
          steps_ = 0;
          out.limits |= io::kLimitTorso;
        }
      }
      prev_ = in.right_pad;
    }
    const S t = target();
    cmd_ += math::clamp(t - cmd_, -max_step_, max_step_);
    out.lift_m = cmd_;
    out.target_m = t;
    return out;
  }

  /// Height target [m]: anchor + steps * Delta z.
  S target() const noexcept { return anchor_ + S(steps_) * step_; }
  S lift_min() const noexcept { return lo_; }
  S lift_max() const noexcept { return hi_; }
  bool has_lift() const noexcept { return has_lift_; }

 private:
  bool has_lift_;
  S lo_, hi_, step_, max_step_;
  std::uint32_t repeat_ticks_;
  S cmd_ = S(0);
  S anchor_ = S(0);
  int steps_ = 0;
  PadDirection prev_ = PadDirection::kNone;
  std::uint32_t held_ = 0;
};

}  // namespace teleop::control
