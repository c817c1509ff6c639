#pragma once
// The simulated robot: the base in the Box2D world, kinematic arms, head, torso and
// grippers that follow their commands under the spec's speed limits, the LiDAR, and 3D
// forward kinematics of each grasping point from the base pose and torso height.

#include <array>

#include "firmware/io/command.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/robots/robot_spec.hpp"
#include "host_sim/lidar.hpp"
#include "host_sim/physics_world.hpp"

namespace teleop::host_sim {

using Pose3 = math::Pose<double>;
using Vec3 = math::Vec3<double>;

class RobotPlant {
 public:
  RobotPlant(const robots::RobotSpec& spec, const SceneLayout& layout, const LidarConfig& lidar);

  /// Moves every joint toward `cmd` for dt [s] under its velocity limit, drives the base,
  /// and refreshes the LiDAR when a scan is due at the new time t_s [s].
  void step(const io::Command<double>& cmd, double dt_s, double t_s);

  /// What the robot's sensors report (joints, torso, head, odometry, latest scan).
  io::RobotState<double> state() const;

  /// Grasping point of arm `side` (robots::kLeft / kRight) in the world frame (computed
  /// once per step: the objects and the operator ask for it many times a tick).
  const Pose3& gripper_pose(std::size_t side) const noexcept { return gripper_[side]; }
  /// Torso link (arm mount frame parent) in the world frame.
  const Pose3& torso_pose() const noexcept { return torso_; }
  /// The base as a 3D pose in the world (z = 0).
  Pose3 base_pose() const;
  /// Gripper speed [m/s] over the last step, world frame.
  double gripper_speed(std::size_t side) const noexcept { return gripper_speed_mps_[side]; }
  /// Sets how far a gripper can close while it holds something [m] (0 when empty).
  void set_gripper_stop(std::size_t side, double opening_m) { gripper_stop_m_[side] = opening_m; }

  const PhysicsWorld& world() const noexcept { return world_; }
  PhysicsWorld& world() noexcept { return world_; }
  const Lidar& lidar() const noexcept { return lidar_; }
  const robots::RobotSpec& spec() const noexcept { return spec_; }
  const std::array<double, 7>& arm_q(std::size_t side) const noexcept { return q_[side]; }
  void set_arm_q(std::size_t side, const std::array<double, 7>& q) {
    q_[side] = q;
    update_poses();
  }
  double torso_lift_m() const noexcept { return lift_m_; }
  /// Measured head pan and tilt [rad].
  const std::array<double, 2>& head_pan_tilt() const noexcept { return head_; }
  void set_torso_lift(double lift_m) {
    lift_m_ = lift_m;
    update_poses();
  }
  /// Recomputes the cached torso and gripper poses (after moving the base by hand).
  void update_poses();
  double gripper_opening_m(std::size_t side) const noexcept { return opening_m_[side]; }

 private:
  const robots::RobotSpec& spec_;
  std::array<kinematics::ChainKinematics<double, 7>, 2> chains_;
  Pose3 lift_origin_;
  Pose3 torso_;
  std::array<Pose3, 2> gripper_;
  std::array<Pose3, 2> tool_in_torso_;  ///< FK cache, valid for fk_q_
  std::array<std::array<double, 7>, 2> fk_q_{};
  std::array<bool, 2> fk_valid_{};
  PhysicsWorld world_;
  Lidar lidar_;
  std::array<std::array<double, 7>, 2> q_{};
  std::array<double, 2> head_{};  ///< pan, tilt [rad]
  double lift_m_ = 0.0;
  std::array<double, 2> opening_m_{};
  std::array<double, 2> gripper_stop_m_{};
  std::array<Vec3, 2> last_gripper_pos_{};
  std::array<Vec3, 2> gripper_velocity_{Vec3::Zero(), Vec3::Zero()};  ///< filtered [m/s]
  std::array<double, 2> gripper_speed_mps_{};
};

/// Base limits of a spec, as the physics world wants them.
BaseDriveLimits base_limits(const robots::RobotSpec& spec);

}  // namespace teleop::host_sim
