#pragma once
// What a robot is, as compile-time data: two 7-DoF arms mounted on a torso link, a pan-tilt
// head, a lift torso (or none), and a planar base. Frames follow REP-103 (x forward, y left,
// z up); `base` is the robot's base_link on the floor plane.

#include <array>
#include <cstddef>

#include "firmware/kinematics/arm_spec.hpp"

namespace teleop::robots {

inline constexpr std::size_t kArmJoints = kinematics::kArmJoints;
inline constexpr std::size_t kLeft = 0;
inline constexpr std::size_t kRight = 1;

using ArmSpec = kinematics::ArmSpec;

struct HeadSpec {
  math::OriginSpec pan_origin;            ///< pan joint in the torso link frame (axis z)
  math::OriginSpec tilt_origin;           ///< tilt joint in the pan link frame
  double pan_lower_rad, pan_upper_rad;    ///< soft limits
  double tilt_lower_rad, tilt_upper_rad;  ///< soft limits; positive tilt looks down
  double max_velocity_radps;
};

struct TorsoSpec {
  bool has_lift;                  ///< false: fixed torso (G1 with the waist locked)
  math::OriginSpec lift_origin;   ///< torso link in base_link at lift = 0
  double lift_min_m, lift_max_m;  ///< lift joint travel
  double max_speed_mps;
};

struct BaseSpec {
  bool holonomic;  ///< omni base: vy is commanded; otherwise vy is always 0
  double max_vx_mps, max_vy_mps, max_wz_radps;
  double max_accel_mps2, max_accel_wz_radps2;
  double footprint_radius_m;  ///< for the simulator and the obstacle distance
};

struct GripperSpec {
  double max_opening_m;  ///< full open
  double max_speed_mps;
};

struct RobotSpec {
  const char* name;
  std::array<ArmSpec, 2> arms;  ///< [kLeft], [kRight]; joint 1 origin = mount on the torso link
  std::array<std::array<double, kArmJoints>, 2> home_q_rad;  ///< start ("home") pose per arm
  HeadSpec head;
  TorsoSpec torso;
  BaseSpec base;
  GripperSpec gripper;
};

}  // namespace teleop::robots
