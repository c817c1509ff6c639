#include "host_sim/robot_plant.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::host_sim {

namespace {
constexpr double kSpeedFilter_s = 0.03;  // gripper speed low-pass time constant [s]

double follow(double current, double target, double max_rate, double dt_s) {
  return current + std::clamp(target - current, -max_rate * dt_s, max_rate * dt_s);
}
}  // namespace

BaseDriveLimits base_limits(const robots::RobotSpec& spec) {
  BaseDriveLimits l;
  l.max_vx_mps = spec.base.max_vx_mps;
  l.max_vy_mps = spec.base.holonomic ? spec.base.max_vy_mps : 0.0;
  l.max_wz_radps = spec.base.max_wz_radps;
  l.max_accel_mps2 = spec.base.max_accel_mps2;
  l.max_accel_wz_radps2 = spec.base.max_accel_wz_radps2;
  l.footprint_radius_m = spec.base.footprint_radius_m;
  return l;
}

RobotPlant::RobotPlant(const robots::RobotSpec& spec, const SceneLayout& layout,
                       const LidarConfig& lidar)
    : spec_(spec),
      chains_{kinematics::ChainKinematics<double, 7>(spec.arms[0]),
              kinematics::ChainKinematics<double, 7>(spec.arms[1])},
      lift_origin_(math::pose_from_origin<double>(spec.torso.lift_origin)),
      world_(layout, base_limits(spec)),
      lidar_(lidar) {
  q_ = spec.home_q_rad;
  lift_m_ = spec.torso.has_lift
                ? std::clamp(layout.torso_lift_m, spec.torso.lift_min_m, spec.torso.lift_max_m)
                : spec.torso.lift_min_m;
  opening_m_ = {spec.gripper.max_opening_m, spec.gripper.max_opening_m};
  update_poses();
  for (std::size_t s = 0; s < 2; ++s) {
    last_gripper_pos_[s] = gripper_pose(s).translation;
  }
  lidar_.update(world_, 0.0);
}

void RobotPlant::step(const io::Command<double>& cmd, double dt_s, double t_s) {
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t j = 0; j < 7; ++j) {
      const kinematics::JointSpec& js = spec_.arms[s].joints[j];
      q_[s][j] = std::clamp(follow(q_[s][j], cmd.arm_q_rad[s][j], js.max_velocity_radps, dt_s),
                            js.lower_rad, js.upper_rad);
    }
    const double target = cmd.gripper_closed[s] ? gripper_stop_m_[s] : spec_.gripper.max_opening_m;
    opening_m_[s] = follow(opening_m_[s], target, spec_.gripper.max_speed_mps, dt_s);
  }
  const robots::HeadSpec& h = spec_.head;
  head_[0] = std::clamp(follow(head_[0], cmd.head_pan_tilt_rad[0], h.max_velocity_radps, dt_s),
                        h.pan_lower_rad, h.pan_upper_rad);
  head_[1] = std::clamp(follow(head_[1], cmd.head_pan_tilt_rad[1], h.max_velocity_radps, dt_s),
                        h.tilt_lower_rad, h.tilt_upper_rad);
  if (spec_.torso.has_lift) {
    lift_m_ = std::clamp(follow(lift_m_, cmd.torso_lift_m, spec_.torso.max_speed_mps, dt_s),
                         spec_.torso.lift_min_m, spec_.torso.lift_max_m);
  }
  const double vy = spec_.base.holonomic ? cmd.base.vy_mps : 0.0;
  world_.step(cmd.base.vx_mps, vy, cmd.base.wz_radps, dt_s);
  lidar_.update(world_, t_s);
  update_poses();
  for (std::size_t s = 0; s < 2; ++s) {
    // Speed as pushing sees it: filtered over ~30 ms, so that the per-tick steps of joints
    // following a 90 Hz rig do not read as fast jabs.
    const Vec3 p = gripper_pose(s).translation;
    const Vec3 v = (p - last_gripper_pos_[s]) / dt_s;
    const double a = dt_s / (kSpeedFilter_s + dt_s);
    gripper_velocity_[s] += (v - gripper_velocity_[s]) * a;
    gripper_speed_mps_[s] = gripper_velocity_[s].norm();
    last_gripper_pos_[s] = p;
  }
}

io::RobotState<double> RobotPlant::state() const {
  io::RobotState<double> st;
  st.arm_q_rad = q_;
  st.gripper_opening_m = opening_m_;
  st.head_pan_tilt_rad = head_;
  st.torso_lift_m = lift_m_;
  const PlanarState b = world_.base();
  st.base = {b.x_m, b.y_m, b.yaw_rad, b.vx_mps, b.vy_mps, b.wz_radps};
  st.scan = lidar_.scan();
  return st;
}

Pose3 RobotPlant::base_pose() const {
  const PlanarState b = world_.base();
  Pose3 p;
  p.rotation = math::rot_z(b.yaw_rad);
  p.translation = Vec3(b.x_m, b.y_m, 0.0);
  return p;
}

void RobotPlant::update_poses() {
  Pose3 lift = lift_origin_;
  lift.translation.z() += lift_m_;
  torso_ = base_pose() * lift;
  for (std::size_t s = 0; s < 2; ++s) {
    // An arm at rest (most ticks) keeps its forward kinematics: 7 sin/cos pairs saved.
    if (!fk_valid_[s] || q_[s] != fk_q_[s]) {
      tool_in_torso_[s] = chains_[s].fk(q_[s]);
      fk_q_[s] = q_[s];
      fk_valid_[s] = true;
    }
    gripper_[s] = torso_ * tool_in_torso_[s];
  }
}

}  // namespace teleop::host_sim
