#pragma once
// Tracking health of one tracked pose (the headset or a hand controller): a sample is
// tracked when it is valid, reported as tracked, and has not moved farther than the jump
// threshold since the previous tracked sample. A larger move in one sample is a tracking
// glitch (the runtime re-localising), never motion to follow.

#include "firmware/control/input_mapping.hpp"
#include "firmware/math/linalg.hpp"

namespace teleop::control {

template <class S>
class TrackingMonitor {
 public:
  /// `jump_m`: the largest move between two consecutive tracked samples [m].
  explicit TrackingMonitor(S jump_m) noexcept : jump_m_(jump_m) {}

  /// The next usable sample starts afresh (never a jump).
  void forget() noexcept { has_last_ = false; }

  /// True when `p` is usable and did not jump. An unusable sample forgets the reference, so
  /// the first sample after a loss is never a jump.
  bool step(const MappedPose<S>& p) noexcept {
    if (!p.usable()) {
      has_last_ = false;
      return false;
    }
    const bool jumped =
        has_last_ && jump_m_ < math::norm(math::Vec3<S>(p.pose.translation - last_m_));
    last_m_ = p.pose.translation;
    has_last_ = true;
    return !jumped;
  }

 private:
  S jump_m_;
  bool has_last_ = false;
  math::Vec3<S> last_m_ = math::Vec3<S>::Zero();  ///< last tracked position [m]
};

}  // namespace teleop::control
