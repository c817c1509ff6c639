#include "hal/dds/ros2_names.hpp"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <system_error>

namespace teleop::dds {

namespace {

constexpr std::string_view kRos2Prefix = "ros2.";
constexpr std::string_view kTopicPrefix = "ros2.topic.";
constexpr std::string_view kControllerPrefix = "ros2.controller.";
constexpr std::string_view kJointPrefix = "ros2.joint.";
constexpr std::string_view kLookaheadKey = "robot.lookahead_s";
/// The longest lookahead accepted [s]: beyond it the arm would lag the operator visibly.
constexpr double kMaxLookaheadS = 1.0;

Ros2Controller make_controller(std::string key, std::initializer_list<const char*> joints) {
  Ros2Controller c;
  c.name = key + "_controller";
  c.topic = std::string("/").append(c.name).append("/joint_trajectory");
  c.key = std::move(key);
  for (const char* j : joints) {
    c.joints[c.joint_count++] = j;
  }
  return c;
}

/// A ROS name component or path: no spaces, no control characters.
bool plain_name(std::string_view v) {
  for (const char ch : v) {
    if (ch <= ' ' || ch == 0x7f) {
      return false;
    }
  }
  return true;
}

std::string bad(const Setting& s, std::string_view why) {
  return std::string(s.where).append(": ").append(s.name).append(": ").append(why);
}

/// The default joint name each configured joint started from, so that `ros2.joint.X` finds
/// the joint even after another setting renamed a different one.
struct JointSlot {
  std::string default_name;
  std::size_t part;
  std::size_t index;
  const Setting* renamed_by;  ///< the setting that renamed it, if one did
};

std::string apply_one(const Setting& s, std::array<JointSlot, kRos2StateJoints>& slots,
                      Ros2Names& names) {
  const std::string_view name = s.name;
  if (name.substr(0, kTopicPrefix.size()) == kTopicPrefix) {
    const std::string_view which = name.substr(kTopicPrefix.size());
    std::string* topic = nullptr;
    if (which == "joint_states") {
      topic = &names.joint_states_topic;
    } else if (which == "odom") {
      topic = &names.odom_topic;
    } else if (which == "scan") {
      topic = &names.scan_topic;
    } else if (which == "cmd_vel") {
      topic = &names.cmd_vel_topic;
    } else if (which == "camera") {
      topic = &names.camera_topic;
    } else {
      for (Ros2Controller& c : names.controllers) {
        if (which == c.key) {
          topic = &c.topic;
        }
      }
    }
    if (topic == nullptr) {
      return bad(s,
                 "unknown ROS 2 topic (joint_states, odom, scan, cmd_vel, camera or a controller)");
    }
    if (s.value.front() != '/' || s.value.size() < 2 || !plain_name(s.value)) {
      return bad(s, std::string("'").append(s.value).append("' is not an absolute ROS name"));
    }
    *topic = s.value;
    return {};
  }
  if (name.substr(0, kControllerPrefix.size()) == kControllerPrefix) {
    const std::string_view which = name.substr(kControllerPrefix.size());
    for (Ros2Controller& c : names.controllers) {
      if (which == c.key) {
        if (!plain_name(s.value) || s.value.find('/') != std::string::npos) {
          return bad(s, std::string("'").append(s.value).append("' is not a controller name"));
        }
        c.name = s.value;
        c.topic = std::string("/").append(c.name).append("/joint_trajectory");
        return {};
      }
    }
    return bad(s,
               "unknown controller (arm_left, arm_right, torso, head, gripper_left, "
               "gripper_right)");
  }
  if (name.substr(0, kJointPrefix.size()) == kJointPrefix) {
    const std::string_view which = name.substr(kJointPrefix.size());
    for (JointSlot& slot : slots) {
      if (which == slot.default_name) {
        if (!plain_name(s.value)) {
          return bad(s, std::string("'").append(s.value).append("' is not a joint name"));
        }
        names.controllers[slot.part].joints[slot.index] = s.value;
        slot.renamed_by = &s;
        return {};
      }
    }
    return bad(s, "unknown joint (the TIAGo++ controllers' joint names)");
  }
  return bad(s, "unknown ROS 2 setting (ros2.topic.*, ros2.controller.*, ros2.joint.*)");
}

std::string apply_lookahead(const Setting& s, Ros2Names& names) {
  double v = 0.0;
  const char* first = s.value.data();
  const char* last = first + s.value.size();
  const auto [end, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || end != last || !std::isfinite(v) || v < 0.0 || v > kMaxLookaheadS) {
    return bad(s, std::string("'").append(s.value).append("' is not a lookahead in [0, 1] s"));
  }
  names.lookahead_s = v;
  return {};
}

}  // namespace

Ros2Names default_ros2_names() {
  Ros2Names n;
  n.controllers[static_cast<std::size_t>(Ros2Part::kArmLeft)] = make_controller(
      "arm_left", {"arm_left_1_joint", "arm_left_2_joint", "arm_left_3_joint", "arm_left_4_joint",
                   "arm_left_5_joint", "arm_left_6_joint", "arm_left_7_joint"});
  n.controllers[static_cast<std::size_t>(Ros2Part::kArmRight)] =
      make_controller("arm_right", {"arm_right_1_joint", "arm_right_2_joint", "arm_right_3_joint",
                                    "arm_right_4_joint", "arm_right_5_joint", "arm_right_6_joint",
                                    "arm_right_7_joint"});
  n.controllers[static_cast<std::size_t>(Ros2Part::kTorso)] =
      make_controller("torso", {"torso_lift_joint"});
  n.controllers[static_cast<std::size_t>(Ros2Part::kHead)] =
      make_controller("head", {"head_1_joint", "head_2_joint"});
  // PAL's gripper controllers list the right finger first.
  n.controllers[static_cast<std::size_t>(Ros2Part::kGripperLeft)] = make_controller(
      "gripper_left", {"gripper_left_right_finger_joint", "gripper_left_left_finger_joint"});
  n.controllers[static_cast<std::size_t>(Ros2Part::kGripperRight)] = make_controller(
      "gripper_right", {"gripper_right_right_finger_joint", "gripper_right_left_finger_joint"});
  n.joint_states_topic = "/joint_states";
  n.odom_topic = "/mobile_base_controller/odom";
  n.scan_topic = "/scan_raw";
  n.cmd_vel_topic = "/mobile_base_controller/cmd_vel_unstamped";
  // The head's RGB camera as PAL's TIAGo publishes it, through image_transport's
  // compressed plugin (JPEG by default).
  n.camera_topic = "/head_front_camera/rgb/image_raw/compressed";
  return n;
}

std::string apply_ros2_settings(const Settings& settings, Ros2Names& names) {
  std::array<JointSlot, kRos2StateJoints> slots{};
  const Ros2Names defaults = default_ros2_names();
  std::size_t k = 0;
  for (std::size_t p = 0; p < kRos2Parts; ++p) {
    for (std::size_t j = 0; j < defaults.controllers[p].joint_count; ++j) {
      slots[k++] = JointSlot{defaults.controllers[p].joints[j], p, j, nullptr};
    }
  }
  for (const Setting& s : settings) {
    const bool ros2 = s.name.rfind(kRos2Prefix, 0) == 0;
    const bool lookahead = s.name == kLookaheadKey;
    if (!ros2 && !lookahead) {
      continue;
    }
    if (s.value.empty()) {
      return bad(s, "empty value");
    }
    std::string err = lookahead ? apply_lookahead(s, names) : apply_one(s, slots, names);
    if (!err.empty()) {
      return err;
    }
  }
  // Two parts under one name would make the robot's joint states ambiguous.
  for (std::size_t a = 0; a < kRos2StateJoints; ++a) {
    const std::string& ja = names.controllers[slots[a].part].joints[slots[a].index];
    for (std::size_t b = a + 1; b < kRos2StateJoints; ++b) {
      if (ja == names.controllers[slots[b].part].joints[slots[b].index]) {
        const Setting* by =
            slots[b].renamed_by != nullptr ? slots[b].renamed_by : slots[a].renamed_by;
        const std::string why = std::string("two joints are both named '").append(ja).append("'");
        return by != nullptr ? bad(*by, why) : why;
      }
    }
  }
  return {};
}

std::string dds_topic_name(std::string_view ros_name) {
  std::string out = "rt";
  if (ros_name.empty() || ros_name.front() != '/') {
    out.push_back('/');
  }
  out.append(ros_name);
  return out;
}

}  // namespace teleop::dds
