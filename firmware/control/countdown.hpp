#pragma once
// The task's countdown shown in the status: the time left [s] at a tick. In fixed point it
// is counted in ticks, converted once, so that a tick does no double arithmetic.

#include <cstdint>

#include "firmware/math/rounding.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::control {

template <class S>
class Countdown {
 public:
  /// `limit_s`: the task's time limit [s] (<= 0: none); `period_s`: the tick period [s].
  Countdown(double limit_s, double period_s) noexcept
      : active_(limit_s > 0.0),
        limit_s_(limit_s),
        period_s_(period_s),
        limit_ticks_(active_ ? math::round_to_u32(limit_s / period_s) : 0U),
        period_(math::from_double<S>(period_s)),
        period4096_(math::from_double<S>(period_s * 4096.0)) {}

  bool active() const noexcept { return active_; }

  /// Time left at `tick` [s], never negative; 0 without a limit.
  S remaining_s(std::uint32_t tick) const noexcept {
    if (!active_) {
      return S(0);
    }
    if constexpr (math::ScalarTraits<S>::kIsFixedPoint) {
      // Split so that neither product overflows Q16.16 over a long task.
      const std::uint32_t left = limit_ticks_ > tick ? limit_ticks_ - tick : 0U;
      return S(static_cast<int>(left / 4096U)) * period4096_ +
             S(static_cast<int>(left % 4096U)) * period_;
    } else {
      const double remaining = limit_s_ - static_cast<double>(tick) * period_s_;
      return math::from_double<S>(remaining > 0.0 ? remaining : 0.0);
    }
  }

 private:
  bool active_;
  double limit_s_;
  double period_s_;
  std::uint32_t limit_ticks_;
  S period_, period4096_;
};

}  // namespace teleop::control
