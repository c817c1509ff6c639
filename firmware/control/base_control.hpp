#pragma once
// Base (constrained): (vx, vy) from the left pad through M_pad, yaw rate from left/right
// on the right pad, safety-aware damping (alpha), then the safety envelope: per-axis speed
// limits and an acceleration limit on speeding up. Slowing down is never delayed: damping,
// link loss and invalid input must act on the tick they fire (the base's own controller
// brakes within its physical limits).

#include <array>
#include <cstdint>

#include "firmware/control/pad_mapping.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/status.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::control {

template <class S>
struct BaseIn {
  std::array<S, 2> left_pad{};  ///< [-1, 1]: x right, y up
  bool left_drives = false;     ///< the left pad may drive (Vive: clicked)
  PadDirection right_pad = PadDirection::kNone;
  S right_x = S(0);          ///< right pad x, used when right_pad is left/right
  bool damping = false;      ///< multiply by alpha this tick
  bool stop = false;         ///< link lost (or input invalid too long): zero now
  bool hold = false;         ///< input invalid this tick: keep the last command
  S extra_yaw_radps = S(0);  ///< assist yaw (head-pan limit), added before the limits
};

template <class S>
struct BaseOut {
  io::BaseTwist<S> twist;
  std::uint32_t limits = 0;
};

template <class S>
class BaseController {
 public:
  BaseController(const robots::BaseSpec& spec, double max_linear_mps, double max_yaw_radps,
                 double alpha, const PadShaper<S>& shaper, double period_s) noexcept
      : holonomic_(spec.holonomic),
        shaper_(shaper),
        v_op_(math::from_double<S>(max_linear_mps)),
        w_op_(math::from_double<S>(max_yaw_radps)),
        alpha_(math::from_double<S>(alpha)),
        vx_max_(math::from_double<S>(spec.max_vx_mps)),
        vy_max_(math::from_double<S>(spec.holonomic ? spec.max_vy_mps : 0.0)),
        wz_max_(math::from_double<S>(spec.max_wz_radps)),
        dv_(math::from_double<S>(spec.max_accel_mps2 * period_s)),
        dw_(math::from_double<S>(spec.max_accel_wz_radps2 * period_s)) {}

  BaseOut<S> step(const BaseIn<S>& in) noexcept {
    BaseOut<S> out;
    if (in.stop) {
      cmd_ = {};
      out.twist = cmd_;
      return out;
    }
    if (in.hold) {
      out.twist = cmd_;
      return out;
    }
    // Pad y (up) is forward (+x), pad x (right) is -y (REP-103 left).
    const std::array<S, 2> f = in.left_drives ? shaper_.map(in.left_pad) : std::array<S, 2>{};
    S vx = f[1] * v_op_;
    S vy = holonomic_ ? -f[0] * v_op_ : S(0);
    S wz = S(0);
    if (in.right_pad == PadDirection::kLeft || in.right_pad == PadDirection::kRight) {
      wz = -shaper_.map_axis(in.right_x) * w_op_;  // pad left = turn left = CCW = +wz
    }
    wz += in.extra_yaw_radps;
    if (in.damping) {
      vx *= alpha_;
      vy *= alpha_;
      wz *= alpha_;
    }
    cmd_.vx_mps = limit(cmd_.vx_mps, vx, vx_max_, dv_, out.limits);
    cmd_.vy_mps = limit(cmd_.vy_mps, vy, vy_max_, dv_, out.limits);
    cmd_.wz_radps = limit(cmd_.wz_radps, wz, wz_max_, dw_, out.limits);
    out.twist = cmd_;
    return out;
  }

  const io::BaseTwist<S>& command() const noexcept { return cmd_; }

 private:
  /// Speed clamp to +-vmax, then: a reduction toward zero passes at once; an increase (or a
  /// sign change, after an immediate stop) moves by at most `dmax` this tick.
  static S limit(S prev, S want, S vmax, S dmax, std::uint32_t& flags) noexcept {
    S w = math::clamp(want, -vmax, vmax);
    if (w != want) {
      flags |= io::kLimitBaseSpeed;
    }
    const bool same_side = !(prev < S(0) && S(0) < w) && !(w < S(0) && S(0) < prev);
    if (same_side && !(math::abs(prev) < math::abs(w))) {
      return w;
    }
    const S from = same_side ? prev : S(0);
    const S next = from + math::clamp(w - from, -dmax, dmax);
    if (next != w) {
      flags |= io::kLimitBaseSpeed;
    }
    return next;
  }

  bool holonomic_;
  PadShaper<S> shaper_;
  S v_op_, w_op_, alpha_;
  S vx_max_, vy_max_, wz_max_;
  S dv_, dw_;  ///< per-tick speed increase limits [m/s], [rad/s]
  io::BaseTwist<S> cmd_{};
};

}  // namespace teleop::control
