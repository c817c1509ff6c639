#pragma once
// Which components the operator is driving this tick (io::ActiveFlag bits in
// TickRecord::active), decided from two consecutive Commands, the clutch state and the
// measured torso lift. The Core calls active_flags() once per tick; the study's measures
// (measures.hpp) are then computed from the bits alone. Definitions: docs/measures.md.
//
// The thresholds are given as rates and turned into per-tick steps once (ActivityThresholds),
// so the definition of "active" does not change with the loop rate and step() does no
// multiplication or division.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/io/command.hpp"
#include "firmware/io/tick_record.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::control {

/// Rate thresholds above which a component counts as active. Defaults sit above the jitter
/// a still operator produces through the head filter and the IK (a few mrad/s) and well
/// below any deliberate motion (head turns and arm motions are tenths of rad/s).
template <class S>
struct ActivityParams {
  /// Head: either of pan or tilt command moving faster than this [rad/s].
  S head_rate_radps = math::from_double<S>(0.05);
  /// Torso: lift command moving faster than this [m/s] (a 0.05 m step is far above it).
  S torso_rate_mps = math::from_double<S>(0.001);
  /// Torso: measured lift farther than this from the command means it is still travelling
  /// to the operator's last target [m].
  S torso_tracking_m = math::from_double<S>(0.002);
  /// Arm: any joint command of an engaged arm moving faster than this [rad/s], its rate
  /// low-passed over `arm_rate_time_constant_s` (ArmActivityMeter).
  S arm_joint_rate_radps = math::from_double<S>(0.05);
  /// The hand arrives at the rig's rate (90 Hz), so the command moves in steps a few ticks
  /// apart, and a still hand trembles (8-12 Hz); a first-order low-pass of this time
  /// constant [s] judges the arm's motion at a person's scale instead of a tick's.
  S arm_rate_time_constant_s = math::from_double<S>(0.05);
  /// Base: commanded planar speed above this [m/s].
  S base_speed_mps = math::from_double<S>(0.005);
  /// Base: commanded yaw rate magnitude above this [rad/s].
  S base_yaw_rate_radps = math::from_double<S>(0.01);
};

/// ActivityParams turned into per-tick thresholds for one fixed tick period.
template <class S>
struct ActivityThresholds {
  S head_step_rad = S(0);        ///< per-tick pan or tilt change [rad]
  S torso_step_m = S(0);         ///< per-tick lift command change [m]
  S torso_tracking_m = S(0);     ///< |command - measured| [m]
  S arm_step_rad = S(0);         ///< per-tick joint command change [rad]
  S base_speed_sq_m2ps2 = S(0);  ///< squared planar speed [m^2/s^2] (no sqrt per tick)
  S base_yaw_rate_radps = S(0);  ///< [rad/s]
  S arm_rate_radps = S(0);       ///< the low-passed joint rate threshold [rad/s]
  S arm_rate_alpha = S(1);       ///< the low-pass's gain per tick, T / (tau + T)
  S inverse_period_hz = S(0);    ///< 1 / T [1/s]
};

/// Per-tick thresholds for a loop of period `period_s` [s] (> 0).
template <class S>
constexpr ActivityThresholds<S> make_activity_thresholds(const ActivityParams<S>& p,
                                                         S period_s) noexcept {
  ActivityThresholds<S> t;
  t.head_step_rad = p.head_rate_radps * period_s;
  t.torso_step_m = p.torso_rate_mps * period_s;
  t.torso_tracking_m = p.torso_tracking_m;
  t.arm_step_rad = p.arm_joint_rate_radps * period_s;
  t.base_speed_sq_m2ps2 = p.base_speed_mps * p.base_speed_mps;
  t.base_yaw_rate_radps = p.base_yaw_rate_radps;
  t.arm_rate_radps = p.arm_joint_rate_radps;
  t.arm_rate_alpha = period_s / (p.arm_rate_time_constant_s + period_s);
  t.inverse_period_hz = S(1) / period_s;
  return t;
}

/// True when |a - b| > eps (strictly), written so that it needs only compare and subtract.
template <class S>
constexpr bool moved_more_than(S a, S b, S eps) noexcept {
  return a - b > eps || b - a > eps;
}

/// The io::ActiveFlag bits of one tick.
///
/// - head:  |pan - pan_prev| > head_step or |tilt - tilt_prev| > head_step.
/// - torso: |lift - lift_prev| > torso_step (the target stepped or the command is ramping),
///          or |lift - torso_measured_m| > torso_tracking (still travelling to the target).
/// - arm i: engaged[i] and (some joint |q - q_prev| > arm_step, or the gripper command
///          changed). A paused arm is never active, whatever it does (homing included).
/// - base:  vx^2 + vy^2 > base_speed^2, or |wz| > base_yaw_rate (the command after damping).
///
/// `previous` is the last tick's command; on the first tick pass `current` for it (nothing
/// has changed yet). `torso_measured_m` is RobotState::torso_lift_m [m]; a profile without a
/// lift torso passes its constant command, which is then never active.
template <class S>
constexpr std::uint32_t active_flags(const io::Command<S>& previous, const io::Command<S>& current,
                                     const std::array<bool, 2>& engaged, S torso_measured_m,
                                     const ActivityThresholds<S>& t) noexcept {
  std::uint32_t bits = 0;
  if (moved_more_than(current.head_pan_tilt_rad[0], previous.head_pan_tilt_rad[0],
                      t.head_step_rad) ||
      moved_more_than(current.head_pan_tilt_rad[1], previous.head_pan_tilt_rad[1],
                      t.head_step_rad)) {
    bits |= io::kActiveHead;
  }
  if (moved_more_than(current.torso_lift_m, previous.torso_lift_m, t.torso_step_m) ||
      moved_more_than(current.torso_lift_m, torso_measured_m, t.torso_tracking_m)) {
    bits |= io::kActiveTorso;
  }
  constexpr std::array<std::uint32_t, 2> kArmBits{io::kActiveLeftArm, io::kActiveRightArm};
  for (std::size_t side = 0; side < 2; ++side) {
    if (!engaged[side]) {
      continue;
    }
    bool moved = current.gripper_closed[side] != previous.gripper_closed[side];
    for (std::size_t j = 0; j < io::kArmJoints && !moved; ++j) {
      moved =
          moved_more_than(current.arm_q_rad[side][j], previous.arm_q_rad[side][j], t.arm_step_rad);
    }
    if (moved) {
      bits |= kArmBits[side];
    }
  }
  const S speed_sq =
      current.base.vx_mps * current.base.vx_mps + current.base.vy_mps * current.base.vy_mps;
  if (speed_sq > t.base_speed_sq_m2ps2 ||
      moved_more_than(current.base.wz_radps, S(0), t.base_yaw_rate_radps)) {
    bits |= io::kActiveBase;
  }
  return bits;
}

}  // namespace teleop::control

namespace teleop::control {

/// active_flags() with the arms judged on their low-passed joint rates: an engaged arm is
/// active when some joint's rate, filtered over ActivityParams::arm_rate_time_constant_s,
/// exceeds arm_joint_rate_radps, or its gripper command changed. The head, torso and base
/// bits are active_flags()'s. Fixed memory: one filtered rate per joint.
template <class S>
class ArmActivityMeter {
 public:
  explicit constexpr ArmActivityMeter(const ActivityThresholds<S>& t) noexcept : t_(t) {}

  /// The io::ActiveFlag bits of this tick (arguments as active_flags()).
  constexpr std::uint32_t step(const io::Command<S>& previous, const io::Command<S>& current,
                               const std::array<bool, 2>& engaged, S torso_measured_m) noexcept {
    constexpr std::array<std::uint32_t, 2> kArmBits{io::kActiveLeftArm, io::kActiveRightArm};
    std::uint32_t bits = active_flags(previous, current, engaged, torso_measured_m, t_) &
                         ~(kArmBits[0] | kArmBits[1]);
    for (std::size_t side = 0; side < 2; ++side) {
      bool moved = current.gripper_closed[side] != previous.gripper_closed[side];
      for (std::size_t j = 0; j < io::kArmJoints; ++j) {
        const S rate =
            (current.arm_q_rad[side][j] - previous.arm_q_rad[side][j]) * t_.inverse_period_hz;
        S& r = rate_[side][j];
        r += t_.arm_rate_alpha * (rate - r);
        moved = moved || moved_more_than(r, S(0), t_.arm_rate_radps);
      }
      if (engaged[side] && moved) {
        bits |= kArmBits[side];
      }
    }
    return bits;
  }

  /// Forgets the filtered rates (a resync: the next command starts from rest).
  constexpr void reset() noexcept { rate_ = {}; }

 private:
  ActivityThresholds<S> t_;
  std::array<std::array<S, io::kArmJoints>, 2> rate_{};
};

}  // namespace teleop::control
