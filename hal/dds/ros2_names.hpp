#pragma once
// Every name the TIAGo++ binding uses on PAL's ROS 2 (Humble) robot: the six trajectory
// controllers with their joints in the order of each controller's YAML, the base's command
// and odometry topics, the laser and the joint states. The defaults are PAL's
// (docs/robot-integration.md cites each); a robot configured differently overrides them
// with `ros2.<key> = value` lines in the parameters file, checked here so that a misspelt
// key is an error and never a silent default.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hal/dds/middleware_settings.hpp"

namespace teleop::dds {

/// The trajectory controllers, in the order the bus publishes them.
enum class Ros2Part : std::uint8_t {
  kArmLeft,
  kArmRight,
  kTorso,
  kHead,
  kGripperLeft,
  kGripperRight,
};
inline constexpr std::size_t kRos2Parts = 6;
/// The most joints one controller drives (an arm).
inline constexpr std::size_t kMaxControllerJoints = 7;
/// Every joint the binding reads from /joint_states (the six controllers' joints).
inline constexpr std::size_t kRos2StateJoints = 7 + 7 + 1 + 2 + 2 + 2;

/// One finger's position when the PAL gripper is commanded open / closed [m]. Each finger is
/// a prismatic joint from 0 (closed) to 0.045 m (open), so the opening (the sum of both) is
/// 0 .. 0.09 m, the TIAGo spec's gripper.max_opening_m (checked in the tests).
inline constexpr double kFingerOpenM = 0.045;
inline constexpr double kFingerClosedM = 0.0;

/// One joint_trajectory_controller: its name, command topic and joints (all of them: PAL's
/// controllers refuse a goal that leaves one out).
struct Ros2Controller {
  std::string key;    ///< the settings' name of the part: "arm_left", "torso", ...
  std::string name;   ///< controller name, e.g. "arm_left_controller"
  std::string topic;  ///< ROS topic, "/<name>/joint_trajectory"
  std::array<std::string, kMaxControllerJoints> joints{};
  std::size_t joint_count = 0;
};

/// All names of the binding, and the trajectory lookahead.
struct Ros2Names {
  std::array<Ros2Controller, kRos2Parts> controllers{};  ///< indexed by Ros2Part
  std::string joint_states_topic;  ///< sensor_msgs/JointState from joint_state_broadcaster
  std::string odom_topic;          ///< nav_msgs/Odometry from mobile_base_controller
  std::string scan_topic;          ///< sensor_msgs/LaserScan, the base laser (unfiltered)
  std::string cmd_vel_topic;       ///< geometry_msgs/Twist to mobile_base_controller
  /// sensor_msgs/CompressedImage of the head camera (image_transport's compressed topic),
  /// forwarded to the operator page; "/head_front_camera/rgb/image_raw/compressed".
  std::string camera_topic;
  /// How far past the next tick each trajectory's single point lies [s]: the controller
  /// reaches the point one tick plus this after it receives it, so a command arriving late
  /// by less than the lookahead still finds the arm moving towards the previous one.
  double lookahead_s = 0.05;
};

/// PAL's defaults for a TIAGo++ (tiago_dual, humble).
Ros2Names default_ros2_names();

/// Applies every `ros2.*` setting of `settings` (and `robot.lookahead_s`) to `names`. Keys:
/// ros2.topic.{joint_states,odom,scan,cmd_vel,camera} (absolute ROS names), ros2.controller.<part>
/// (a controller's name; its topic follows), ros2.joint.<PAL's joint name> (the joint's name
/// on this robot). Other `robot.*` and `unitree.*` settings are not this binding's and are
/// left alone. Returns an empty string, or one line naming the setting's `where`.
std::string apply_ros2_settings(const Settings& settings, Ros2Names& names);

/// The controller of `part`.
inline const Ros2Controller& controller(const Ros2Names& names, Ros2Part part) {
  return names.controllers[static_cast<std::size_t>(part)];
}

/// The DDS topic rmw_cyclonedds_cpp gives a ROS topic: "rt" + the fully qualified name, so
/// "/joint_states" is "rt/joint_states". A relative name is taken in the root namespace.
std::string dds_topic_name(std::string_view ros_name);

}  // namespace teleop::dds
