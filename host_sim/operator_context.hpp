#pragma once
// What a scripted operator's actions share: the rig (controller and headset state in the
// OpenXR stage frame), what the person remembers about each engaged arm, and what it sees.
// Private to scripted_operator.cpp and operator_actions.cpp.

#include <array>
#include <random>

#include "firmware/control/input_mapping.hpp"
#include "host_sim/scripted_operator.hpp"

namespace teleop::host_sim {

/// The fixed change of axes OpenXR stage -> robot (REP-103), the core's own.
inline const math::Mat3<double>& stage_to_robot() {
  static const math::Mat3<double> c = control::openxr_to_rep103_axes<double>();
  return c;
}

/// One hand of the rig, in the OpenXR stage frame.
struct HandRig {
  Vec3 position_stage = Vec3::Zero();  ///< [m]
  math::Mat3<double> rotation_stage = math::Mat3<double>::Identity();
  bool grip = false;     ///< pressed this tick
  bool trigger = false;  ///< held: the core closes the gripper while it is held
  bool menu = false;
  std::array<double, 2> pad{};
  bool pad_pressed = false;
};

/// What the operator remembers about an engaged arm: where the controller and the hand were
/// when it engaged (the control origin the core also stored), and a learned correction.
struct HandTrack {
  bool engaged = false;
  Vec3 controller_at_engage_base = Vec3::Zero();
  Vec3 hand_at_engage_torso = Vec3::Zero();
  Vec3 bias_m = Vec3::Zero();
};

struct OperatorContext {
  Observation obs;
  double dt_s = 0.002;
  OperatorStyle style;
  Strategy strategy = Strategy::kSequential;
  std::mt19937 rng;
  std::array<HandRig, 2> hands;
  std::array<HandTrack, 2> tracks;
  Vec3 head_position_stage{0.0, 1.6, 0.0};
  double head_yaw_rad = 0.0, head_pitch_rad = 0.0;  ///< the person's own head angles
  TargetFn gaze;
  bool right_pad_claimed = false;
  int timeouts = 0;

  const RobotPlant& plant() const { return *obs.plant; }
  const io::Status<double>& status() const { return *obs.status; }
};

/// Turns the person's head a tick's worth toward looking at `target_world` (closed loop on
/// the robot's measured head).
void look_toward_target(OperatorContext& ctx, const Vec3& target_world);

}  // namespace teleop::host_sim
