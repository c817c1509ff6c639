#pragma once
// TIAGo OMNI++ / TIAGo++ (dual arm, lift torso, omni base). Numbers from pal-robotics
// tiago_robot @9c460fb and tiago_dual_robot @263d3af; see docs/robots.md for each source.

#include "firmware/robots/robot_spec.hpp"

namespace teleop::robots {

namespace tiago_detail {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kHalfPi = kPi / 2.0;
inline constexpr double deg(double d) {
  return d * kPi / 180.0;
}

// The TIAGo++ arm (arm.urdf.xacro with tiago_dual = 1, reflect = 1). Joint 1's origin is
// the mount, given per side. Soft limits: 0.07 rad inside for joints 1-4, 0.02 for 5-7.
constexpr ArmSpec make_arm(math::OriginSpec mount) {
  return ArmSpec{
      {{
          {"arm_1", mount, {0, 0, 1}, deg(-67.5), deg(90.0), 0.07, 1.95},
          {"arm_2",
           {{0.125, -0.0195, -0.031}, {-kHalfPi, 0, 0}},
           {0, 0, 1},
           deg(-67.5),
           deg(90.0),
           0.07,
           1.95},
          {"arm_3",
           {{0.0895, 0, -0.0015}, {-kHalfPi, 0, kHalfPi}},
           {0, 0, 1},
           deg(-45.0),
           deg(225.0),
           0.07,
           2.35},
          {"arm_4",
           {{-0.02, -0.027, -0.222}, {-kHalfPi, -kHalfPi, 0}},
           {0, 0, 1},
           deg(-22.5),
           deg(135.0),
           0.07,
           2.35},
          {"arm_5",
           {{-0.162, 0.02, 0.027}, {kHalfPi, -kHalfPi, -kHalfPi}},
           {0, 0, 1},
           deg(-120.0),
           deg(120.0),
           0.02,
           1.95},
          {"arm_6",
           {{0, 0, 0.15}, {0, -kHalfPi, -kHalfPi}},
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
      // Grasping point: arm_tool_link (0.046 along arm_7's z, wrist-2010) then the PAL
      // gripper's grasping frame further along the same line (see docs/robots.md).
      {{0, 0, 0.046 + 0.12}, {kHalfPi, -kHalfPi, kPi}},
  };
}
}  // namespace tiago_detail

inline constexpr RobotSpec kTiagoSpec{
    "tiago",
    {tiago_detail::make_arm(
         {{0.02556, 0.19, -0.171}, {tiago_detail::kPi, 0, tiago_detail::kHalfPi}}),
     tiago_detail::make_arm({{0.02556, -0.19, -0.171}, {0, 0, -tiago_detail::kHalfPi}})},
    {{{0.2, 0.7, 0.0, 1.5, 0.0, 0.0, 0.0}, {0.2, 0.7, 0.0, 1.5, 0.0, 0.0, 0.0}}},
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
