#include "host_sim/gui_warnings.hpp"

#include <cstdio>

namespace teleop::host_sim {

std::string gui_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<GuiWarning> gui_warnings(const io::Status<double>& s, const control::ControlParams& p) {
  std::vector<GuiWarning> w;
  const std::uint32_t l = s.limits_hit;
  const auto add = [&w](const char* key, std::string text) {
    w.push_back(GuiWarning{key, std::move(text)});
  };
  if ((s.input_flags & io::kInputLost) != 0U) {
    add("input_lost", "INPUT LOST - base stopped");
  }
  if ((s.input_flags & (io::kInputTrackingLostLeft | io::kInputTrackingLostRight)) != 0U) {
    add("tracking_lost", "CONTROLLER TRACKING LOST");
  }
  if (s.damping_active) {
    add("base_slowed",
        std::string("BASE SLOWED (x").append(gui_number(p.damping_alpha)).append(")"));
  }
  if ((l & io::kLimitHeadPan) != 0U) {
    add("head_pan_limit", "HEAD PAN LIMIT");
  }
  if ((l & io::kLimitHeadTilt) != 0U) {
    add("head_tilt_limit", "HEAD TILT LIMIT");
  }
  if ((l & (io::kLimitLeftArmReach | io::kLimitRightArmReach)) != 0U) {
    add("arm_cannot_reach", "ARM CANNOT REACH");
  }
  if ((l & (io::kLimitLeftArmJoint | io::kLimitRightArmJoint)) != 0U) {
    add("arm_joint_limit", "ARM JOINT LIMIT");
  }
  if ((l & io::kLimitTorso) != 0U) {
    add("torso_at_limit", "TORSO AT LIMIT");
  }
  if (s.minimap.proximity == io::Proximity::kRed) {
    add("obstacle_close",
        std::string("OBSTACLE < ").append(gui_number(p.proximity_red_m)).append(" m"));
  }
  if (s.minimap.proximity == io::Proximity::kNoScan) {
    add("no_lidar_scan", "NO LIDAR SCAN");
  }
  return w;
}

}  // namespace teleop::host_sim
