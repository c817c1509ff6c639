#pragma once
// The base LiDAR: a planar fan of Box2D ray casts from the base centre, at its own rate,
// that sees every static body (walls, furniture) and not the base itself.

#include <cstdint>

#include "firmware/io/robot_state.hpp"
#include "host_sim/physics_world.hpp"

namespace teleop::host_sim {

struct LidarConfig {
  int rays = 360;               ///< <= io::kMaxScanRays; evenly over a full turn
  double rate_hz = 15.0;        ///< scans per second (a typical 2D LiDAR)
  double range_max_m = 10.0;    ///< no return beyond this [m]
  double mount_offset_m = 0.0;  ///< ray origin ahead of the base centre [m]
};

/// Casts the fan from the base's current pose. Ranges are from the ray origin, in the base
/// frame (angle 0 = +x, CCW), `range_max_m` where nothing is hit.
void cast_scan(const PhysicsWorld& world, const LidarConfig& cfg, io::RangeScan<double>& out);

/// Emits a scan every 1/rate_hz of simulated time and holds the last one in between, like
/// a real sensor that is slower than the control loop.
class Lidar {
 public:
  explicit Lidar(const LidarConfig& cfg) : cfg_(cfg) {}
  /// Call once per tick with the simulated time [s]; refreshes `scan()` when one is due.
  void update(const PhysicsWorld& world, double t_s);
  const io::RangeScan<double>& scan() const noexcept { return scan_; }
  const LidarConfig& config() const noexcept { return cfg_; }

 private:
  LidarConfig cfg_;
  io::RangeScan<double> scan_{};
  std::uint32_t next_scan_ = 0;  ///< index of the next scan due (time = index / rate)
};

}  // namespace teleop::host_sim
