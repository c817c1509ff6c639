#pragma once
// The top-down Box2D world: zero gravity, the walls and furniture as static bodies, and the
// robot's base as a dynamic disc driven to the commanded twist under acceleration limits.
// Every contact that begins between the base and anything static counts as a collision.

#include <box2d/box2d.h>

#include <memory>

#include "host_sim/scene_layout.hpp"

namespace teleop::host_sim {

/// Limits of the base drive, from the robot's spec.
struct BaseDriveLimits {
  double max_vx_mps = 0.3, max_vy_mps = 0.3, max_wz_radps = 0.5;
  double max_accel_mps2 = 0.5, max_accel_wz_radps2 = 1.0;
  double footprint_radius_m = 0.3;
};

/// Planar base pose and velocity (velocity in the base frame).
struct PlanarState {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double vx_mps = 0.0, vy_mps = 0.0, wz_radps = 0.0;
};

class PhysicsWorld {
 public:
  PhysicsWorld(const SceneLayout& layout, const BaseDriveLimits& limits);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances by dt [s] with the base driven toward the twist (base frame, [m/s], [rad/s]).
  /// The twist is clamped to the limits and its change to the acceleration limits, so the
  /// body never jumps; walls stop the body through Box2D's contact solver.
  void step(double vx_mps, double vy_mps, double wz_radps, double dt_s);

  PlanarState base() const noexcept;
  /// Contacts begun between the base and a wall or piece of furniture since the start.
  int collisions() const noexcept;
  const b2World& world() const noexcept { return *world_; }
  const b2Body* base_body() const noexcept { return base_; }
  /// Teleports the base (for tests and scene set-up); velocity is zeroed.
  void set_base_pose(double x_m, double y_m, double yaw_rad);

 private:
  class ContactCounter;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactCounter> counter_;
  b2Body* base_ = nullptr;
  BaseDriveLimits limits_;
  double vx_world_ = 0.0, vy_world_ = 0.0, wz_ = 0.0;  ///< commanded velocity state
};

}  // namespace teleop::host_sim
