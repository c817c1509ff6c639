#pragma once
// An arm's return to its start pose (the menu button): a straight joint-space line where
// the slowest joint, relative to its homing speed, sets the pace, so that all joints arrive
// together, none exceeds its speed, and the last step ends exactly at home.

#include <array>

#include "firmware/math/scalar.hpp"

namespace teleop::control {

template <class S, std::size_t N>
class ArmHoming {
 public:
  using Joints = std::array<S, N>;

  /// `home`: the start pose, inside the soft limits [rad]; `max_step`: per-joint homing
  /// step [rad per tick], each > 0.
  ArmHoming(const Joints& home, const Joints& max_step) noexcept
      : home_(home), max_step_(max_step) {}

  /// Moves `q` one tick toward home; true when it has arrived (q == home exactly).
  bool step(Joints& q) const noexcept {
    S ratio = S(0);
    for (std::size_t j = 0; j < N; ++j) {
      ratio = math::max(ratio, math::abs(home_[j] - q[j]) / max_step_[j]);
    }
    if (!(S(1) < ratio)) {
      q = home_;
      return true;
    }
    for (std::size_t j = 0; j < N; ++j) {
      q[j] += (home_[j] - q[j]) / ratio;
    }
    return false;
  }

  const Joints& home() const noexcept { return home_; }

 private:
  Joints home_;
  Joints max_step_;
};

}  // namespace teleop::control
