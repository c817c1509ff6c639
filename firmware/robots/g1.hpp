#pragma once
// Unitree G1 29-DoF rev_1_0 upper body: both 7-DoF arms on torso_link with the waist locked,
// no neck (the head camera is fixed), no lift torso, the walking base commanded as a planar
// velocity. Numbers from unitreerobotics/unitree_ros @d6f13aa robots/g1_description/
// g1_29dof_rev_1_0.urdf, each side as the file writes it (tests/kinematics/
// published_fk_test.cpp checks both arms); see docs/robots.md for each source and every
// choice made here.

#include "firmware/robots/robot_spec.hpp"

namespace teleop::robots {

namespace g1_detail {
inline constexpr double kHalfPi = 1.57079632679489661923;

/// The URDF gives hard limits only; soft limits here are 0.02 rad inside (our choice).
inline constexpr double kSoft = 0.02;
/// URDF <limit velocity>: 37 rad/s for shoulder, elbow and wrist roll, 22 for wrist pitch
/// and yaw (motor-side numbers; the control core applies its own, lower arm speed limit).
inline constexpr double kVelArm = 37.0;
inline constexpr double kVelWrist = 22.0;
/// Grasping point: 0.05 m beyond the palm frame (rubber hand origin) along its x, about the
/// middle of the rubber hand (our choice).
inline constexpr double kPalmToGrasp = 0.05;

/// side = +1 left, -1 right. The right arm is the file's left arm with every y, the origins'
/// roll and yaw angles and the shoulder roll limits negated (so the limits swap), except the
/// shoulder's y: 0.10022 left, -0.10021 right, as the file has it.
constexpr ArmSpec make_arm(double side) {
  const double s = side;
  return ArmSpec{
      {{
          {"shoulder_pitch",
           {{0.0039563, s > 0 ? 0.10022 : -0.10021, 0.24778},  // URDF: 0.10022 / -0.10021
            {0.27931 * s, 5.4949e-05, -0.00019159 * s}},
           {0, 1, 0},
           -3.0892,
           2.6704,
           kSoft,
           kVelArm},
          {"shoulder_roll",
           {{0, 0.038 * s, -0.013831}, {-0.27925 * s, 0, 0}},
           {1, 0, 0},
           s > 0 ? -1.5882 : -2.2515,
           s > 0 ? 2.2515 : 1.5882,
           kSoft,
           kVelArm},
          {"shoulder_yaw",
           {{0, 0.00624 * s, -0.1032}, {0, 0, 0}},
           {0, 0, 1},
           -2.618,
           2.618,
           kSoft,
           kVelArm},
          {"elbow",
           {{0.015783, 0, -0.080518}, {0, 0, 0}},
           {0, 1, 0},
           -1.0472,
           2.0944,
           kSoft,
           kVelArm},
          {"wrist_roll",
           {{0.100, 0.00188791 * s, -0.010}, {0, 0, 0}},
           {1, 0, 0},
           -1.972222054,
           1.972222054,
           kSoft,
           kVelArm},
          {"wrist_pitch",
           {{0.038, 0, 0}, {0, 0, 0}},
           {0, 1, 0},
           -1.614429558,
           1.614429558,
           kSoft,
           kVelWrist},
          {"wrist_yaw",
           {{0.046, 0, 0}, {0, 0, 0}},
           {0, 0, 1},
           -1.614429558,
           1.614429558,
           kSoft,
           kVelWrist},
      }},
      // hand_palm_joint (0.0415, +-0.003, 0) on wrist_yaw_link, then kPalmToGrasp along x.
      {{0.0415 + kPalmToGrasp, 0.003 * s, 0}, {0, 0, 0}},
  };
}

/// torso_link above the floor with the robot standing [m]: pelvis at 0.793 (the standing
/// pelvis height of unitree_ros g1_29dof_rev_1_0.xml, <body name="pelvis" pos="0 0 0.793">)
/// + waist_roll_joint origin z 0.044 (waist joints at 0); x -0.0039635.
inline constexpr double kTorsoHeight = 0.793 + 0.044;
}  // namespace g1_detail

inline constexpr RobotSpec kG1Spec{
    "g1",
    {g1_detail::make_arm(1.0), g1_detail::make_arm(-1.0)},
    // Home: arms hanging slightly away from the body, forearms forward and a little down
    // (at q = 0 the G1's forearm already points forward).
    {{{0.0, 0.2, 0.0, 0.3, 0.0, 0.0, 0.0}, {0.0, -0.2, 0.0, 0.3, 0.0, 0.0, 0.0}}},
    // No neck: the "head" is the fixed d435 camera (d435_joint on torso_link, pitched
    // 0.8308 rad down). Pan is pinned at 0 and tilt at the camera's pitch, so the head
    // block commands nothing and reports a limit whenever the operator turns away.
    {{{0.0576235, 0.01753, 0.42987}, {0, 0, 0}},
     {{0, 0, 0}, {g1_detail::kHalfPi, 0, 0}},
     0.0,
     0.0,
     0.8307767239493009,
     0.8307767239493009,
     0.0},
    {false, {{-0.0039635, 0, g1_detail::kTorsoHeight}, {0, 0, 0}}, 0.0, 0.0, 0.0},
    // Walking base as a planar velocity: conservative limits well inside the locomotion
    // controller's range (our choice; see docs/robots.md).
    {true, 0.3, 0.2, 0.5, 0.5, 1.0, 0.3},
    // The rev_1_0 rubber hand does not move; the numbers serve the optional Dex3-1 hand.
    {0.08, 0.1},
};

}  // namespace teleop::robots
