#pragma once
// Head (free-form): R_head = LPF(R_h * Rot(theta_offset)), then pan and tilt extracted,
// clamped to the head's limits and rate limited. The paper's Rot_x is about the headset's
// lateral axis (OpenXR x, right); in REP-103 body axes that axis is -y, so the downward
// offset is Rot_y(+theta) (positive pitch looks down, as positive tilt does on the robot).

#include <array>
#include <cstdint>

#include "firmware/io/status.hpp"
#include "firmware/math/rotation_filter.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::control {

template <class S>
struct HeadIn {
  math::Mat3<S> headset_in_base;  ///< headset rotation, REP-103 body axes, base frame
  bool usable = false;            ///< valid, tracked, link alive: otherwise hold
};

template <class S>
struct HeadOut {
  std::array<S, 2> pan_tilt_rad{};  ///< [rad]; positive tilt looks down
  std::uint32_t limits = 0;         ///< io::LimitFlag bits
  S pan_unclamped_rad = S(0);       ///< pan before clamping (for the pan-limit assist) [rad]
};

template <class S>
class HeadController {
 public:
  HeadController(const robots::HeadSpec& spec, double offset_rad, double cutoff_hz,
                 double period_s) noexcept
      : filter_(math::from_double<S>(math::low_pass_alpha(cutoff_hz, period_s))),
        offset_(math::rot_y(math::from_double<S>(offset_rad))),
        pan_lo_(math::from_double<S>(spec.pan_lower_rad)),
        pan_hi_(math::from_double<S>(spec.pan_upper_rad)),
        tilt_lo_(math::from_double<S>(spec.tilt_lower_rad)),
        tilt_hi_(math::from_double<S>(spec.tilt_upper_rad)),
        max_step_(math::from_double<S>(spec.max_velocity_radps * period_s)) {}

  /// Starts at the measured head (no motion on the first tick).
  void reset(const std::array<S, 2>& pan_tilt) noexcept {
    cmd_ = {math::clamp(pan_tilt[0], pan_lo_, pan_hi_),
            math::clamp(pan_tilt[1], tilt_lo_, tilt_hi_)};
  }

  HeadOut<S> step(const HeadIn<S>& in) noexcept {
    HeadOut<S> out;
    if (!in.usable) {
      out.pan_tilt_rad = cmd_;
      out.pan_unclamped_rad = cmd_[0];
      return out;
    }
    const math::Mat3<S> target = in.headset_in_base * offset_;
    const auto& q = filter_.step(math::matrix_to_quat(target));
    const math::Mat3<S> r = math::quat_to_matrix(q[0], q[1], q[2], q[3]);
    const S fx = r(0, 0);
    const S fy = r(1, 0);
    const S fz = r(2, 0);
    const S pan = math::atan2(fy, fx);
    const S tilt = math::atan2(-fz, math::safe_sqrt(fx * fx + fy * fy));
    out.pan_unclamped_rad = pan;
    const S pan_c = math::clamp(pan, pan_lo_, pan_hi_);
    const S tilt_c = math::clamp(tilt, tilt_lo_, tilt_hi_);
    if (pan_c != pan) {
      out.limits |= io::kLimitHeadPan;
    }
    if (tilt_c != tilt) {
      out.limits |= io::kLimitHeadTilt;
    }
    const std::array<S, 2> want{pan_c, tilt_c};
    for (std::size_t i = 0; i < 2; ++i) {
      const S d = want[i] - cmd_[i];
      const S dc = math::clamp(d, -max_step_, max_step_);
      if (dc != d) {
        out.limits |= io::kLimitJointVelocity;
      }
      cmd_[i] += dc;
    }
    out.pan_tilt_rad = cmd_;
    return out;
  }

  const math::RotationLowPass<S>& filter() const noexcept { return filter_; }

 private:
  math::RotationLowPass<S> filter_;
  math::Mat3<S> offset_;
  S pan_lo_, pan_hi_, tilt_lo_, tilt_hi_;
  S max_step_;  ///< [rad] per tick
  std::array<S, 2> cmd_{};
};

}  // namespace teleop::control
