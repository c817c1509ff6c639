#pragma once
// What the robot reports each tick: measured joints, torso, head, base odometry and the
// latest range scan.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::io {

inline constexpr std::size_t kArmJoints = 7;
inline constexpr std::size_t kMaxScanRays = 360;

/// A planar range scan from the base LiDAR, in the base frame (angle 0 = +x, CCW positive).
template <class S>
struct RangeScan {
  std::array<S, kMaxScanRays> ranges_m{};  ///< [m]; >= range_max_m means no return
  S angle_min_rad = S(0);                  ///< angle of ranges_m[0] [rad]
  S angle_increment_rad = S(0);            ///< [rad]
  S range_max_m = S(0);                    ///< [m]
  std::uint16_t count = 0;                 ///< rays in use, <= kMaxScanRays
  std::uint32_t sequence = 0;              ///< increases with each new scan
};

/// Base pose and velocity. Pose in the odometry frame; velocity in the base frame.
template <class S>
struct BaseState {
  S x_m = S(0), y_m = S(0), yaw_rad = S(0);
  S vx_mps = S(0), vy_mps = S(0), wz_radps = S(0);
};

template <class S>
struct RobotState {
  std::array<std::array<S, kArmJoints>, 2> arm_q_rad{};  ///< measured joints [0] left [1] right
  std::array<S, 2> gripper_opening_m{};                  ///< measured finger opening [m]
  std::array<S, 2> head_pan_tilt_rad{};                  ///< measured head [rad]
  S torso_lift_m = S(0);                                 ///< measured lift joint [m]
  BaseState<S> base;
  RangeScan<S> scan;
};

}  // namespace teleop::io
