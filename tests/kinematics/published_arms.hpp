#pragma once
// Both arms of both robots as their makers publish them: every joint from the arm's mount
// on the torso link to the tool link, fixed joints included, transcribed from the
// descriptions. The profiles in firmware/robots are checked against this table
// (published_fk_test.cpp); nothing in the firmware reads it.
//
// Conventions are URDF's: an origin is the child joint frame in the parent link frame,
// xyz [m] then rpy [rad] as R = Rz(yaw) Ry(pitch) Rx(roll); a revolute joint then turns
// about its axis, given in the joint frame. Every number is the string the description
// evaluates to (xacro writes Python's shortest round-trip form, so a double written here
// is the description's double).
//
// Sources. Each joint below names its source by the tag in brackets.
//
// TIAGo++: tiago_dual.urdf.xacro evaluated with its defaults (arm_left/right tiago-arm,
// wrist-2010, schunk-ft, pal-gripper; tiago_dual = 1 on both arms, reflect = -1 left,
// +1 right; no_safety_eps false), deg_to_rad = 0.01745329251994329577 [U].
//   [D] pal-robotics/tiago_dual_robot @3582d52952ce29bae728140eb99f1a5eab38a227
//       (humble-devel) tiago_dual_description/robots/tiago_dual.urdf.xacro: the two arm
//       mounts (the origin blocks passed to tiago_arm), reflect, the defaults
//   [A] pal-robotics/tiago_robot @9c460fbebf00813497665a35ba64da8aad86c177 (humble-devel)
//       tiago_description/urdf/arm/arm.urdf.xacro: joints 1-4 and arm_tool_joint
//   [W] same commit, tiago_description/urdf/arm/wrist.urdf.xacro: joints 5-7
//   [F] same commit, tiago_description/urdf/sensors/ftsensor.urdf.xacro: the F/T sensor
//   [E] same commit, tiago_description/urdf/end_effector/end_effector.urdf.xacro: the
//       origin block for the PAL gripper (parent wrist_<side>_ft_tool_link with the sensor)
//   [G] pal-robotics/pal_gripper @879fcbcff466bdb979d7e2a74f80a6714cf2907e
//       pal_gripper_description/urdf/gripper.urdf.xacro: gripper_joint (inserts [E]'s
//       origin) and gripper_grasping_frame_joint. This is the newest stored version (the
//       gripper interface as 3.5.0 describes the real one); humble-devel 3.1.0 @b633656
//       had the grasping frame at z -0.12 instead of -0.13 (docs/robots.md, "gripper").
//   [U] pal-robotics/pal_urdf_utils @a8f3bec9b8371a898225f2cb12f53e599e757168
//       (humble-devel) urdf/deg_to_rad.urdf.xacro
// Not in the chain: gripper_<side>_tool_joint (a sibling of gripper_joint with the same
// origin) and the two finger joints (children of gripper_link).
//
// G1:
//   [G1] unitreerobotics/unitree_ros @d6f13aad60320ce1d60a07b82a76b5a553f2a0a9 (master)
//        robots/g1_description/g1_29dof_rev_1_0.urdf (plain URDF, every value literal).
// The arms hang from torso_link (downstream of the waist, which the profile locks at 0);
// the chain ends at <side>_rubber_hand through the fixed <side>_hand_palm_joint.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::kinematics::published {

enum class JointType : std::uint8_t { kRevolute, kFixed };

/// One URDF joint. Limits and axis are meaningful for revolute joints only.
struct UrdfJoint {
  const char* name;
  JointType type;
  std::array<double, 3> xyz_m;    ///< origin translation in the parent link [m]
  std::array<double, 3> rpy_rad;  ///< origin rotation, fixed-axis roll, pitch, yaw [rad]
  std::array<double, 3> axis;     ///< unit rotation axis in the joint frame
  double lower_rad;               ///< <limit lower>
  double upper_rad;               ///< <limit upper>
  double velocity_radps;          ///< <limit velocity>
  double effort_nm;               ///< <limit effort>
  bool has_safety_controller;     ///< the joint has a <safety_controller> (TIAGo)
  double soft_lower_rad;          ///< <safety_controller soft_lower_limit>, when it has one
  double soft_upper_rad;          ///< <safety_controller soft_upper_limit>, when it has one
};

constexpr UrdfJoint revolute(const char* name, std::array<double, 3> xyz, std::array<double, 3> rpy,
                             std::array<double, 3> axis, double lower, double upper,
                             double velocity, double effort) {
  return {name, JointType::kRevolute, xyz, rpy, axis, lower, upper, velocity, effort, false, 0, 0};
}

/// A revolute joint with a safety controller (soft limits).
constexpr UrdfJoint revolute(const char* name, std::array<double, 3> xyz, std::array<double, 3> rpy,
                             std::array<double, 3> axis, double lower, double upper,
                             double velocity, double effort, double soft_lower, double soft_upper) {
  return {name, JointType::kRevolute, xyz,       rpy, axis, lower, upper, velocity, effort,
          true, soft_lower,           soft_upper};
}

constexpr UrdfJoint fixed(const char* name, std::array<double, 3> xyz, std::array<double, 3> rpy) {
  return {name, JointType::kFixed, xyz, rpy, {0, 0, 0}, 0, 0, 0, 0, false, 0, 0};
}

/// An arm: the joints from its mount on `mount_link` to `tool_link`, in chain order.
template <std::size_t N>
struct PublishedArm {
  const char* mount_link;
  const char* tool_link;
  std::array<UrdfJoint, N> joints;
};

inline constexpr std::size_t kTiagoChainJoints = 12;  // 7 revolute + 5 fixed
inline constexpr std::size_t kG1ChainJoints = 8;      // 7 revolute + 1 fixed

// TIAGo++ soft limits: hard limits moved in by arm_eps = 0.07 (joints 1-4) and
// wrist_eps = 0.02 (5-7), as [A] and [W] write them.

/// TIAGo++ left arm, reflect = -1: torso_lift_link -> gripper_left_grasping_frame.
inline constexpr PublishedArm<kTiagoChainJoints> kTiagoLeft{
    "torso_lift_link",
    "gripper_left_grasping_frame",
    {{
        // [D] xyz="0.02556 0.19 -0.171" rpy="${180 * deg_to_rad} 0 ${90 * deg_to_rad}";
        // [A] axis, limit (arm_1 -67.5 .. 90 deg with tiago_dual = 1), 1.95 rad/s, 43.0
        revolute("arm_left_1_joint", {0.02556, 0.19, -0.171},
                 {3.141592653589793, 0, 1.5707963267948966}, {0, 0, 1}, -1.1780972450961724,
                 1.5707963267948966, 1.95, 43.0, -1.1080972450961724, 1.5007963267948965),
        // [A] xyz="0.125 ${tiago_dual * -0.0195} ${reflect * -0.031}"
        //     rpy="${reflect * tiago_dual * -90.0 * deg_to_rad} 0.0 0.0"; -67.5 .. 90 deg
        revolute("arm_left_2_joint", {0.125, -0.0195, 0.031}, {1.5707963267948966, 0.0, 0.0},
                 {0, 0, 1}, -1.1780972450961724, 1.5707963267948966, 1.95, 43.0,
                 -1.1080972450961724, 1.5007963267948965),
        // [A] xyz="0.0895 0.0 -0.0015" (not reflected: the same on both arms)
        //     rpy="${-90.0 * deg_to_rad} ${(90.0 - reflect * 90.0) * deg_to_rad}
        //          ${reflect * 90.0 * deg_to_rad}"; -45 .. 225 deg, 2.35 rad/s, 26
        revolute("arm_left_3_joint", {0.0895, 0.0, -0.0015},
                 {-1.5707963267948966, 3.141592653589793, -1.5707963267948966}, {0, 0, 1},
                 -0.7853981633974483, 3.9269908169872414, 2.35, 26, -0.7153981633974482,
                 3.8569908169872416),
        // [A] xyz="-0.02 -0.027 ${reflect * -0.222}"
        //     rpy="${reflect * -90.0 * deg_to_rad} ${-90.0 * deg_to_rad} 0"; -22.5 .. 135 deg
        revolute("arm_left_4_joint", {-0.02, -0.027, 0.222},
                 {1.5707963267948966, -1.5707963267948966, 0.0}, {0, 0, 1}, -0.39269908169872414,
                 2.356194490192345, 2.35, 26, -0.32269908169872413, 2.286194490192345),
        // [W] xyz="${reflect * -0.162} ${reflect*0.02} ${reflect * 0.027}"
        //     rpy="90 -90 -90 deg"; +-120 deg, 1.95 rad/s, 3
        revolute("arm_left_5_joint", {0.162, -0.02, -0.027},
                 {1.5707963267948966, -1.5707963267948966, -1.5707963267948966}, {0, 0, 1},
                 -2.0943951023931953, 2.0943951023931953, 1.95, 3, -2.0743951023931952,
                 2.0743951023931952),
        // [W] xyz="0 0 ${reflect * 0.15}" rpy="0 -90 -90 deg"; +-wrist_6_range = 81 deg
        //     (has_ft_sensor), 1.76 rad/s, 6.6
        revolute("arm_left_6_joint", {0, 0, -0.15}, {0.0, -1.5707963267948966, -1.5707963267948966},
                 {0, 0, 1}, -1.413716694115407, 1.413716694115407, 1.76, 6.6, -1.3937166941154069,
                 1.3937166941154069),
        // [W] xyz="0 0 0" rpy="90 0 90 deg"; +-120 deg, 1.76 rad/s, 6.6
        revolute("arm_left_7_joint", {0, 0, 0}, {1.5707963267948966, 0.0, 1.5707963267948966},
                 {0, 0, 1}, -2.0943951023931953, 2.0943951023931953, 1.76, 6.6, -2.0743951023931952,
                 2.0743951023931952),
        // [A] xyz="0 0 ${reflect * tool_link_z_offset}" (0.046, wrist-2010)
        //     rpy="${90.0 * deg_to_rad} ${reflect * -90.0 * deg_to_rad} ${180 * deg_to_rad}"
        fixed("arm_left_tool_joint", {0, 0, -0.046},
              {1.5707963267948966, 1.5707963267948966, 3.141592653589793}),
        // [F] xyz="${0.0157*0.5} 0 0" rpy="90 0 90 deg" (no reflect parameter)
        fixed("wrist_left_ft_joint", {0.00785, 0, 0}, {1.5707963267948966, 0, 1.5707963267948966}),
        // [F] xyz="0 0 ${0.0157*0.5 + 0.00975*0.5}" rpy="-90 -90 0 deg"
        fixed("wrist_left_tool_joint", {0, 0, 0.012725},
              {-1.5707963267948966, -1.5707963267948966, 0}),
        // [E] xyz="0.01 0 0" rpy="${90*deg_to_rad} ${90*deg_to_rad} ${-90*deg_to_rad}" into
        // [G] gripper_joint (the gripper has no side parameter)
        fixed("gripper_left_joint", {0.01, 0, 0},
              {1.5707963267948966, 1.5707963267948966, -1.5707963267948966}),
        // [G] xyz="0 0 -0.13" rpy="-1.5708 1.5708 0" (rounded literals, not pi/2)
        fixed("gripper_left_grasping_frame_joint", {0, 0, -0.13}, {-1.5708, 1.5708, 0}),
    }},
};

/// TIAGo++ right arm, reflect = +1: torso_lift_link -> gripper_right_grasping_frame.
inline constexpr PublishedArm<kTiagoChainJoints> kTiagoRight{
    "torso_lift_link",
    "gripper_right_grasping_frame",
    {{
        // [D] xyz="0.02556 -0.19 -0.171" rpy="0 0 ${-90 * deg_to_rad}"; [A] as on the left
        revolute("arm_right_1_joint", {0.02556, -0.19, -0.171}, {0, 0, -1.5707963267948966},
                 {0, 0, 1}, -1.1780972450961724, 1.5707963267948966, 1.95, 43.0,
                 -1.1080972450961724, 1.5007963267948965),
        // [A] as on the left, reflect = 1
        revolute("arm_right_2_joint", {0.125, -0.0195, -0.031}, {-1.5707963267948966, 0.0, 0.0},
                 {0, 0, 1}, -1.1780972450961724, 1.5707963267948966, 1.95, 43.0,
                 -1.1080972450961724, 1.5007963267948965),
        // [A] xyz="0.0895 0.0 -0.0015", as on the left
        revolute("arm_right_3_joint", {0.0895, 0.0, -0.0015},
                 {-1.5707963267948966, 0.0, 1.5707963267948966}, {0, 0, 1}, -0.7853981633974483,
                 3.9269908169872414, 2.35, 26, -0.7153981633974482, 3.8569908169872416),
        // [A]
        revolute("arm_right_4_joint", {-0.02, -0.027, -0.222},
                 {-1.5707963267948966, -1.5707963267948966, 0.0}, {0, 0, 1}, -0.39269908169872414,
                 2.356194490192345, 2.35, 26, -0.32269908169872413, 2.286194490192345),
        // [W]
        revolute("arm_right_5_joint", {-0.162, 0.02, 0.027},
                 {1.5707963267948966, -1.5707963267948966, -1.5707963267948966}, {0, 0, 1},
                 -2.0943951023931953, 2.0943951023931953, 1.95, 3, -2.0743951023931952,
                 2.0743951023931952),
        // [W]
        revolute("arm_right_6_joint", {0, 0, 0.15}, {0.0, -1.5707963267948966, -1.5707963267948966},
                 {0, 0, 1}, -1.413716694115407, 1.413716694115407, 1.76, 6.6, -1.3937166941154069,
                 1.3937166941154069),
        // [W]
        revolute("arm_right_7_joint", {0, 0, 0}, {1.5707963267948966, 0.0, 1.5707963267948966},
                 {0, 0, 1}, -2.0943951023931953, 2.0943951023931953, 1.76, 6.6, -2.0743951023931952,
                 2.0743951023931952),
        // [A]
        fixed("arm_right_tool_joint", {0, 0, 0.046},
              {1.5707963267948966, -1.5707963267948966, 3.141592653589793}),
        // [F]
        fixed("wrist_right_ft_joint", {0.00785, 0, 0}, {1.5707963267948966, 0, 1.5707963267948966}),
        // [F]
        fixed("wrist_right_tool_joint", {0, 0, 0.012725},
              {-1.5707963267948966, -1.5707963267948966, 0}),
        // [E], [G]
        fixed("gripper_right_joint", {0.01, 0, 0},
              {1.5707963267948966, 1.5707963267948966, -1.5707963267948966}),
        // [G]
        fixed("gripper_right_grasping_frame_joint", {0, 0, -0.13}, {-1.5708, 1.5708, 0}),
    }},
};

/// G1 left arm: torso_link -> left_rubber_hand. [G1], every value as the file writes it.
inline constexpr PublishedArm<kG1ChainJoints> kG1Left{
    "torso_link",
    "left_rubber_hand",
    {{
        revolute("left_shoulder_pitch_joint", {0.0039563, 0.10022, 0.24778},
                 {0.27931, 5.4949E-05, -0.00019159}, {0, 1, 0}, -3.0892, 2.6704, 37, 25),
        revolute("left_shoulder_roll_joint", {0, 0.038, -0.013831}, {-0.27925, 0, 0}, {1, 0, 0},
                 -1.5882, 2.2515, 37, 25),
        revolute("left_shoulder_yaw_joint", {0, 0.00624, -0.1032}, {0, 0, 0}, {0, 0, 1}, -2.618,
                 2.618, 37, 25),
        revolute("left_elbow_joint", {0.015783, 0, -0.080518}, {0, 0, 0}, {0, 1, 0}, -1.0472,
                 2.0944, 37, 25),
        revolute("left_wrist_roll_joint", {0.100, 0.00188791, -0.010}, {0, 0, 0}, {1, 0, 0},
                 -1.972222054, 1.972222054, 37, 25),
        revolute("left_wrist_pitch_joint", {0.038, 0, 0}, {0, 0, 0}, {0, 1, 0}, -1.614429558,
                 1.614429558, 22, 5),
        revolute("left_wrist_yaw_joint", {0.046, 0, 0}, {0, 0, 0}, {0, 0, 1}, -1.614429558,
                 1.614429558, 22, 5),
        fixed("left_hand_palm_joint", {0.0415, 0.003, 0}, {0, 0, 0}),
    }},
};

/// G1 right arm: torso_link -> right_rubber_hand. [G1]. Not the exact mirror of the left:
/// shoulder y -0.10021 (left 0.10022).
inline constexpr PublishedArm<kG1ChainJoints> kG1Right{
    "torso_link",
    "right_rubber_hand",
    {{
        revolute("right_shoulder_pitch_joint", {0.0039563, -0.10021, 0.24778},
                 {-0.27931, 5.4949E-05, 0.00019159}, {0, 1, 0}, -3.0892, 2.6704, 37, 25),
        revolute("right_shoulder_roll_joint", {0, -0.038, -0.013831}, {0.27925, 0, 0}, {1, 0, 0},
                 -2.2515, 1.5882, 37, 25),
        revolute("right_shoulder_yaw_joint", {0, -0.00624, -0.1032}, {0, 0, 0}, {0, 0, 1}, -2.618,
                 2.618, 37, 25),
        revolute("right_elbow_joint", {0.015783, 0, -0.080518}, {0, 0, 0}, {0, 1, 0}, -1.0472,
                 2.0944, 37, 25),
        revolute("right_wrist_roll_joint", {0.100, -0.00188791, -0.010}, {0, 0, 0}, {1, 0, 0},
                 -1.972222054, 1.972222054, 37, 25),
        revolute("right_wrist_pitch_joint", {0.038, 0, 0}, {0, 0, 0}, {0, 1, 0}, -1.614429558,
                 1.614429558, 22, 5),
        revolute("right_wrist_yaw_joint", {0.046, 0, 0}, {0, 0, 0}, {0, 0, 1}, -1.614429558,
                 1.614429558, 22, 5),
        fixed("right_hand_palm_joint", {0.0415, -0.003, 0}, {0, 0, 0}),
    }},
};

}  // namespace teleop::kinematics::published
