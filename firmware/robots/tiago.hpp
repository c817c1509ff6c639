#pragma once
// TIAGo OMNI++ / TIAGo++ (dual arm, lift torso, omni base), configured as wrist-2010 with the
// Schunk FT sensor and the PAL gripper on both arms (the tiago_dual description's defaults).
// Numbers from pal-robotics tiago_dual_robot @3582d52 (humble-devel), tiago_robot @9c460fb
// and pal_gripper @879fcbc; docs/robots.md gives the source of every number, and
// tests/kinematics/published_fk_test.cpp checks both arms against the descriptions.

#include "firmware/robots/robot_spec.hpp"

namespace teleop::robots {

namespace tiago_detail {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kHalfPi = kPi / 2.0;
/// Degrees to radians, for limits that the description writes in degrees.
inline constexpr double deg(double d) {
  return d * kPi / 180.0;
}

/// Grasping point along arm_7's z axis [m]: arm_tool_link 0.046 (wrist-2010), Schunk FT
/// sensor 0.0157/2 + (0.0157/2 + 0.00975/2) = 0.020575, gripper_link 0.01 on
/// wrist_ft_tool_link's x, and gripper_grasping_frame 0.13 further along the same line
/// (pal_gripper @879fcbc; docs/robots.md, "Grasping point", for the gripper version).
inline constexpr double kGraspOffsetM = 0.046 + 0.020575 + 0.01 + 0.13;

/// The TIAGo++ arm (arm.urdf.xacro with tiago_dual = 1; reflect = 1 right, -1 left).
/// Joint 1's origin is the mount on torso_lift_link. Soft limits: 0.07 rad inside the hard
/// limits for joints 1-4, 0.02 rad for 5-7 (safety_controller). arm_6 is +-81 deg because
/// the FT sensor is fitted (wrist-2010 without it: +-90 deg).
constexpr ArmSpec make_arm(math::OriginSpec mount, double reflect) {
  const double r = reflect;
  return ArmSpec{
      {{
          {"arm_1", mount, {0, 0, 1}, deg(-67.5), deg(90.0), 0.07, 1.95},
          {"arm_2",
           {{0.125, -0.0195, -0.031 * r}, {-kHalfPi * r, 0, 0}},
           {0, 0, 1},
           deg(-67.5),
           deg(90.0),
           0.07,
           1.95},
          // z = -0.0015 on both arms: the description does not reflect it, so the left
          // arm is the mirror image of the right but for 3 mm along axis 2.
          {"arm_3",
           {{0.0895, 0, -0.0015}, {-kHalfPi, kHalfPi - r * kHalfPi, r * kHalfPi}},
           {0, 0, 1},
           deg(-45.0),
           deg(225.0),
           0.07,
           2.35},
          {"arm_4",
           {{-0.02, -0.027, -0.222 * r}, {-kHalfPi * r, -kHalfPi, 0}},
           {0, 0, 1},
           deg(-22.5),
           deg(135.0),
           0.07,
           2.35},
          {"arm_5",
           {{-0.162 * r, 0.02 * r, 0.027 * r}, {kHalfPi, -kHalfPi, -kHalfPi}},
           {0, 0, 1},
           deg(-120.0),
           deg(120.0),
           0.02,
           1.95},
          {"arm_6",
           {{0, 0, 0.15 * r}, {0, -kHalfPi, -kHalfPi}},
           {0, 0, 1},
           deg(-81.0),
           deg(81.0),
           0.02,
           1.76},
          {"arm_7",
           {{0, 0, 0}, {kHalfPi, 0, kHalfPi}},
           {0, 0, 1},
           deg(-120.0),
           deg(120.0),
           0.02,
           1.76},
      }},
      // gripper_grasping_frame in arm_7_link: arm_tool (0.046 r, rpy 90,-90 r,180) * FT
      // sensor * gripper_link (0.01, rpy 90,90,-90) * grasping frame (0,0,-0.13, rpy -90,90,0)
      // composes to a pure offset along arm_7's z and Ry(-90 deg r): right (0.206575 z,
      // Ry(-90 deg)), left (-0.206575 z, Ry(+90 deg)). The description writes the grasping
      // frame's rpy as +-1.5708; we take the pi/2 it stands for (5.2 microrad; docs/robots.md).
      {{0, 0, kGraspOffsetM * r}, {0, -kHalfPi * r, 0}},
  };
}
}  // namespace tiago_detail

/// The TIAGo++ robot. Arms [kLeft], [kRight] as mounted on torso_lift_link (tiago_dual.urdf.xacro).
inline constexpr RobotSpec kTiagoSpec{
    "tiago",
    {tiago_detail::make_arm(
         {{0.02556, 0.19, -0.171}, {tiago_detail::kPi, 0, tiago_detail::kHalfPi}}, -1.0),
     tiago_detail::make_arm({{0.02556, -0.19, -0.171}, {0, 0, -tiago_detail::kHalfPi}}, 1.0)},
    // Home (the teleoperation start pose): elbow bent, grasping point 0.5 m ahead of and
    // 0.1 m below torso_lift_link, gripper pointing forward and 34 deg down; every joint
    // >= 0.25 rad inside its soft limits and q6 = -1 rad, well off the wrist singularity
    // (docs/robots.md). Equal joint values on both arms give mirror-image poses but for
    // arm_3's offset: the left grasping point is 3 mm off the mirror image, along -axis 2.
    {{{0.36, -0.84, 1.18, 2.03, 0.0, -1.0, -1.05}, {0.36, -0.84, 1.18, 2.03, 0.0, -1.0, -1.05}}},
    {{{0.182, 0, 0}, {0, 0, 0}},
     {{0.005, 0, 0.098}, {tiago_detail::kHalfPi, 0, 0}},
     tiago_detail::deg(-75.0) + 0.07,
     tiago_detail::deg(75.0) - 0.07,
     tiago_detail::deg(-60.0) + 0.07,
     tiago_detail::deg(45.0) - 0.07,
     3.0},
    {true, {{-0.062, 0, 0.193 + 0.597}, {0, 0, 0}}, 0.0, 0.35, 0.07},
    {true, 0.3, 0.3, 0.5, 0.5, 1.0, 0.3},
    {0.09, 0.1},
};

}  // namespace teleop::robots
