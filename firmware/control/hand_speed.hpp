#pragma once
// The operator's controller speeds [m/s] in the robot frame, from consecutive new samples:
// a repeated sample carries no motion information, so the last speed is kept until the
// next one, and after a gap longer than the link timeout the motion between two samples is
// not a speed.

#include <array>
#include <cstdint>

#include "firmware/control/input_mapping.hpp"
#include "firmware/math/linalg.hpp"

namespace teleop::control {

template <class S>
class HandSpeedMeter {
 public:
  /// `period`: the tick period [s]; `timeout_ticks`: the link timeout in ticks.
  HandSpeedMeter(S period, std::uint32_t timeout_ticks) noexcept
      : period_(period), timeout_(timeout_ticks) {}

  /// One tick; returns both hands' speeds [m/s] ([0] left, [1] right).
  const std::array<S, 2>& step(const std::array<MappedHand<S>, 2>& hands,
                               bool new_sample) noexcept {
    if (ticks_since_sample_ <= timeout_) {
      ++ticks_since_sample_;
    }
    if (!new_sample) {
      return speed_;
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const MappedPose<S>& p = hands[i].pose;
      if (p.usable() && ref_valid_[i] && ticks_since_sample_ <= timeout_) {
        const S dt = period_ * S(static_cast<int>(ticks_since_sample_));
        speed_[i] = math::norm(math::Vec3<S>(p.pose.translation - ref_m_[i])) / dt;
      } else {
        speed_[i] = S(0);
      }
      ref_valid_[i] = p.usable();
      if (p.usable()) {
        ref_m_[i] = p.pose.translation;
      }
    }
    ticks_since_sample_ = 0;
    return speed_;
  }

 private:
  S period_;
  std::uint32_t timeout_;
  std::array<math::Vec3<S>, 2> ref_m_{math::Vec3<S>::Zero(), math::Vec3<S>::Zero()};
  std::array<bool, 2> ref_valid_{};
  std::array<S, 2> speed_{};
  std::uint32_t ticks_since_sample_ = 0;
};

}  // namespace teleop::control
