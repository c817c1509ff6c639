#pragma once
// The answer every arm IK solver gives: joints that are always inside the soft limits, and
// an explicit status that says how good they are.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::kinematics {

enum class IkStatus : std::uint8_t {
  kSolved = 0,                  ///< pose reached within the solver's tolerance
  kOutOfReach = 1,              ///< position unreachable: q is the nearest reachable pose
  kOrientationUnreachable = 2,  ///< position reached, orientation not within limits: nearest
  kInvalidInput = 3,  ///< NaN/Inf or not a rotation (detail/ik_input.hpp): q is q_prev, made safe
  /// (ArmController, bounded solvers) the search has no usable answer within this tick's
  /// work budget yet; it continues on the arm's next IK tick, and meanwhile the arm only
  /// closes on the last accepted answer.
  kPending = 4,
  /// The bounded search found no answer within the limits, and the position is not proven
  /// unreachable (kOutOfReach) nor the pose with the position reached (kOrientationUnreachable):
  /// q is the nearest pose it found; the target may be reachable.
  kNotFound = 5,
};

template <class S, std::size_t N>
struct IkResult {
  std::array<S, N> q{};  ///< [rad], inside the soft limits
  IkStatus status = IkStatus::kInvalidInput;
  S position_error_m = S(0);       ///< |p(FK(q)) - p_target| [m]
  S orientation_error_rad = S(0);  ///< angle between R(FK(q)) and R_target [rad]
};

/// Tolerances a solver uses to call a pose solved.
template <class S>
struct IkTolerance {
  S position_m;
  S orientation_rad;
};

}  // namespace teleop::kinematics
