// The binding's names: PAL's defaults, the ROS to DDS topic mapping, and the settings that
// change them (a misspelt or empty one is an error that says where it came from).

#include "hal/dds/ros2_names.hpp"

#include <gtest/gtest.h>

#include <string>

namespace teleop::dds {
namespace {

Setting at(std::string name, std::string value) {
  return Setting{std::move(name), std::move(value), "params.txt:3"};
}

TEST(Ros2Names, Defaults_ArePalTiagoDual) {
  const Ros2Names n = default_ros2_names();
  EXPECT_EQ(n.joint_states_topic, "/joint_states");
  EXPECT_EQ(n.odom_topic, "/mobile_base_controller/odom");
  EXPECT_EQ(n.scan_topic, "/scan_raw");
  EXPECT_EQ(n.cmd_vel_topic, "/mobile_base_controller/cmd_vel_unstamped");
  EXPECT_DOUBLE_EQ(n.lookahead_s, 0.05);
  const char* expected[kRos2Parts] = {"arm_left_controller",     "arm_right_controller",
                                      "torso_controller",        "head_controller",
                                      "gripper_left_controller", "gripper_right_controller"};
  const std::size_t joints[kRos2Parts] = {7, 7, 1, 2, 2, 2};
  for (std::size_t p = 0; p < kRos2Parts; ++p) {
    EXPECT_EQ(n.controllers[p].name, expected[p]);
    EXPECT_EQ(n.controllers[p].topic,
              std::string("/").append(expected[p]).append("/joint_trajectory"));
    EXPECT_EQ(n.controllers[p].joint_count, joints[p]);
  }
  const Ros2Controller& arm = controller(n, Ros2Part::kArmRight);
  for (std::size_t j = 0; j < 7; ++j) {
    EXPECT_EQ(arm.joints[j],
              std::string("arm_right_").append(std::to_string(j + 1)).append("_joint"));
  }
  EXPECT_EQ(controller(n, Ros2Part::kTorso).joints[0], "torso_lift_joint");
  EXPECT_EQ(controller(n, Ros2Part::kHead).joints[0], "head_1_joint");
  EXPECT_EQ(controller(n, Ros2Part::kHead).joints[1], "head_2_joint");
  EXPECT_EQ(controller(n, Ros2Part::kGripperRight).joints[0], "gripper_right_right_finger_joint");
  EXPECT_EQ(controller(n, Ros2Part::kGripperRight).joints[1], "gripper_right_left_finger_joint");
}

TEST(Ros2Names, DdsTopic_IsRtPlusTheFullyQualifiedName) {
  EXPECT_EQ(dds_topic_name("/joint_states"), "rt/joint_states");
  EXPECT_EQ(dds_topic_name("/arm_left_controller/joint_trajectory"),
            "rt/arm_left_controller/joint_trajectory");
  EXPECT_EQ(dds_topic_name("scan"), "rt/scan");
}

TEST(Ros2Settings, OverrideChangesTheTopic) {
  Ros2Names n = default_ros2_names();
  const Settings s = {at("ros2.topic.scan", "/scan"),
                      at("ros2.topic.cmd_vel", "/key_vel"),
                      at("ros2.controller.head", "my_head_controller"),
                      at("ros2.topic.torso", "/torso/command"),
                      at("ros2.joint.head_2_joint", "neck_tilt"),
                      at("robot.lookahead_s", "0.1"),
                      at("robot.state_timeout_s", "0.2"),  // not this binding's
                      at("unitree.topic.lowstate", "rt/lowstate")};
  ASSERT_EQ(apply_ros2_settings(s, n), "");
  EXPECT_EQ(n.scan_topic, "/scan");
  EXPECT_EQ(dds_topic_name(n.scan_topic), "rt/scan");
  EXPECT_EQ(n.cmd_vel_topic, "/key_vel");
  EXPECT_EQ(controller(n, Ros2Part::kHead).name, "my_head_controller");
  EXPECT_EQ(controller(n, Ros2Part::kHead).topic, "/my_head_controller/joint_trajectory");
  EXPECT_EQ(controller(n, Ros2Part::kTorso).topic, "/torso/command");
  EXPECT_EQ(controller(n, Ros2Part::kHead).joints[1], "neck_tilt");
  EXPECT_DOUBLE_EQ(n.lookahead_s, 0.1);
}

TEST(Ros2Settings, UnknownKey_IsAnErrorNamingWhere) {
  Ros2Names n = default_ros2_names();
  EXPECT_EQ(apply_ros2_settings({at("ros2.topic.scna", "/scan")}, n),
            "params.txt:3: ros2.topic.scna: unknown ROS 2 topic (joint_states, odom, scan, "
            "cmd_vel, camera or a controller)");
  EXPECT_EQ(apply_ros2_settings({at("ros2.speed", "1")}, n),
            "params.txt:3: ros2.speed: unknown ROS 2 setting (ros2.topic.*, ros2.controller.*, "
            "ros2.joint.*)");
  const std::string joint = apply_ros2_settings({at("ros2.joint.arm_left_8_joint", "x")}, n);
  EXPECT_EQ(joint.rfind("params.txt:3: ros2.joint.arm_left_8_joint: unknown joint", 0), 0U)
      << joint;
  const std::string ctl = apply_ros2_settings({at("ros2.controller.base", "x")}, n);
  EXPECT_EQ(ctl.rfind("params.txt:3: ros2.controller.base: unknown controller", 0), 0U) << ctl;
}

TEST(Ros2Settings, EmptyOrMalformedValue_IsAnErrorNamingWhere) {
  Ros2Names n = default_ros2_names();
  EXPECT_EQ(apply_ros2_settings({at("ros2.topic.scan", "")}, n),
            "params.txt:3: ros2.topic.scan: empty value");
  EXPECT_EQ(apply_ros2_settings({at("ros2.topic.scan", "scan")}, n),
            "params.txt:3: ros2.topic.scan: 'scan' is not an absolute ROS name");
  EXPECT_EQ(apply_ros2_settings({at("ros2.controller.head", "a/b")}, n),
            "params.txt:3: ros2.controller.head: 'a/b' is not a controller name");
  EXPECT_EQ(apply_ros2_settings({at("robot.lookahead_s", "2")}, n),
            "params.txt:3: robot.lookahead_s: '2' is not a lookahead in [0, 1] s");
  EXPECT_EQ(apply_ros2_settings({at("robot.lookahead_s", "nan")}, n),
            "params.txt:3: robot.lookahead_s: 'nan' is not a lookahead in [0, 1] s");
  EXPECT_EQ(n.scan_topic, "/scan_raw");
}

TEST(Ros2Settings, TwoJointsWithOneName_AreAnError) {
  Ros2Names n = default_ros2_names();
  const std::string err = apply_ros2_settings({at("ros2.joint.head_1_joint", "head_2_joint")}, n);
  EXPECT_EQ(err,
            "params.txt:3: ros2.joint.head_1_joint: two joints are both named "
            "'head_2_joint'");
}

}  // namespace
}  // namespace teleop::dds
