#pragma once
// First-order low-pass filter on rotations: each tick the state moves a fixed fraction of
// the way toward the target along the great circle (slerp). For a step input this is the
// rotation analogue of y += alpha (x - y), with alpha = 1 - exp(-2 pi f_c dt).

#include <array>
#include <cmath>

#include "firmware/math/rotation.hpp"

namespace teleop::math {

/// The per-tick slerp fraction for a cutoff f_c [Hz] at tick period dt [s] (computed on the
/// host or at compile time in double, then converted once).
inline double low_pass_alpha(double cutoff_hz, double period_s) noexcept {
  return 1.0 - std::exp(-2.0 * 3.14159265358979323846 * cutoff_hz * period_s);
}

template <class S>
class RotationLowPass {
 public:
  /// alpha in (0, 1]: 1 passes the target through.
  explicit RotationLowPass(S alpha) noexcept : alpha_(alpha) {}

  /// Starts the filter at q (no transient from identity).
  void reset(const std::array<S, 4>& q) noexcept {
    state_ = q;
    initialised_ = true;
  }

  /// One tick toward `target` (a unit quaternion). Returns the filtered rotation.
  const std::array<S, 4>& step(const std::array<S, 4>& target) noexcept {
    if (!initialised_) {
      reset(target);
    } else {
      state_ = slerp(state_, target, alpha_);
    }
    return state_;
  }

  const std::array<S, 4>& state() const noexcept { return state_; }
  bool initialised() const noexcept { return initialised_; }

 private:
  S alpha_;
  std::array<S, 4> state_{S(1), S(0), S(0), S(0)};
  bool initialised_ = false;
};

}  // namespace teleop::math
