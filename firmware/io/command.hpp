#pragma once
// What the core commands each tick. Every field is always inside the robot's limits.

#include <array>

#include "firmware/io/robot_state.hpp"

namespace teleop::io {

template <class S>
struct BaseTwist {
  S vx_mps = S(0);    ///< forward [m/s], base frame
  S vy_mps = S(0);    ///< left [m/s], base frame (0 on a non-holonomic base)
  S wz_radps = S(0);  ///< yaw rate [rad/s], CCW positive
};

template <class S>
struct Command {
  std::array<S, 2> head_pan_tilt_rad{};                  ///< [rad]
  std::array<std::array<S, kArmJoints>, 2> arm_q_rad{};  ///< joint targets [0] left [1] right
  std::array<bool, 2> gripper_closed{};                  ///< true = close, false = open
  S torso_lift_m = S(0);                                 ///< lift joint target [m]
  BaseTwist<S> base;
};

}  // namespace teleop::io
