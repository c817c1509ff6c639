// The Box2D world and the LiDAR: ranges against distances computed by hand, collisions
// counted when the base is driven into a wall, the drive's acceleration limit, the scan rate.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/robots/tiago.hpp"
#include "host_sim/lidar.hpp"
#include "host_sim/physics_world.hpp"
#include "host_sim/robot_plant.hpp"

namespace teleop::host_sim {
namespace {

constexpr double kDt = 0.002;

/// A 4 x 3 m room centred on the origin, with one 0.4 x 0.6 m box at (1.0, 0.5).
SceneLayout test_room() {
  SceneLayout l;
  l.room = {{0.0, 0.0}, {2.0, 1.5}};
  l.furniture.push_back({"box", {{1.0, 0.5}, {0.2, 0.3}}, 0.7, {0.7}});
  return l;
}

double ray(const io::RangeScan<double>& s, double angle_rad) {
  const double k = (angle_rad - s.angle_min_rad) / s.angle_increment_rad;
  return s.ranges_m[static_cast<std::size_t>(std::lround(k)) % s.count];
}

TEST(Lidar, RangesMatchAnalyticDistances_WhenBaseAtOrigin) {
  // GIVEN the base at the origin facing +x in the test room
  PhysicsWorld world(test_room(), BaseDriveLimits{});
  io::RangeScan<double> scan{};
  // WHEN one scan is cast
  cast_scan(world, LidarConfig{}, scan);
  // THEN walls and the box are where geometry says (Box2D works in float: 1 mm)
  ASSERT_EQ(scan.count, 360);
  EXPECT_NEAR(ray(scan, -M_PI / 2.0), 1.5, 1e-3);  // south wall at y = -1.5
  EXPECT_NEAR(ray(scan, -M_PI), 2.0, 1e-3);        // west wall at x = -2
  // Toward the box's near face x = 0.8 at angle atan2(0.5, 0.8): range = 0.8 / cos(angle).
  const double a = std::atan2(0.5, 0.8);
  const double k = std::round((a + M_PI) / scan.angle_increment_rad);
  const double a_ray = -M_PI + k * scan.angle_increment_rad;
  EXPECT_NEAR(ray(scan, a_ray), 0.8 / std::cos(a_ray), 1e-3);
  // Straight ahead (y = 0) passes below the box (y in [0.2, 0.8]): the east wall at x = 2.
  EXPECT_NEAR(ray(scan, 0.0), 2.0, 1e-3);
}

TEST(Lidar, RangesRotateWithBase_WhenBaseTurned) {
  PhysicsWorld world(test_room(), BaseDriveLimits{});
  world.set_base_pose(0.0, 0.0, M_PI / 2.0);
  io::RangeScan<double> scan{};
  cast_scan(world, LidarConfig{}, scan);
  // Base +x now points north: the north wall (y = 1.5) is at angle 0 in the base frame.
  EXPECT_NEAR(ray(scan, 0.0), 1.5, 1e-3);
  EXPECT_NEAR(ray(scan, M_PI / 2.0), 2.0, 1e-3);  // base left = world west
}

TEST(Lidar, NoReturnGivesRangeMax_WhenNothingInRange) {
  PhysicsWorld world(test_room(), BaseDriveLimits{});
  LidarConfig cfg;
  cfg.range_max_m = 1.0;
  io::RangeScan<double> scan{};
  cast_scan(world, cfg, scan);
  EXPECT_DOUBLE_EQ(ray(scan, -M_PI), 1.0);  // the west wall is 2 m away
}

TEST(Lidar, ScansAtItsOwnRate_WhenTickedAt500Hz) {
  PhysicsWorld world(test_room(), BaseDriveLimits{});
  Lidar lidar(LidarConfig{});
  for (int i = 0; i <= 500; ++i) {  // 0 .. 1 s inclusive
    lidar.update(world, i * kDt);
  }
  EXPECT_EQ(lidar.scan().sequence, 16U);  // scans at 0, 1/15, ..., 15/15 s
}

TEST(PhysicsWorld, CountsOneCollisionAndStops_WhenDrivenIntoWall) {
  // GIVEN the base 1 m from the east wall (x = 2)
  SceneLayout l = test_room();
  l.furniture.clear();
  l.base_x_m = 1.0;
  BaseDriveLimits lim;
  PhysicsWorld world(l, lim);
  // WHEN it is driven east at 0.3 m/s for 6 s
  for (int i = 0; i < 3000; ++i) {
    world.step(0.3, 0.0, 0.0, kDt);
  }
  // THEN it touched the wall once and stands at the wall, footprint against it
  EXPECT_EQ(world.collisions(), 1);
  EXPECT_NEAR(world.base().x_m, 2.0 - lim.footprint_radius_m, 0.02);
  EXPECT_LT(std::abs(world.base().vx_mps), 0.05);
}

TEST(PhysicsWorld, NoCollision_WhenDrivingInFreeSpace) {
  SceneLayout l = test_room();
  l.furniture.clear();
  PhysicsWorld world(l, BaseDriveLimits{});
  for (int i = 0; i < 1000; ++i) {
    world.step(0.2, 0.1, 0.3, kDt);
  }
  EXPECT_EQ(world.collisions(), 0);
}

TEST(PhysicsWorld, VelocityRampsUnderAccelerationLimit_WhenStepCommanded) {
  SceneLayout l = test_room();
  l.furniture.clear();
  BaseDriveLimits lim;
  lim.max_accel_mps2 = 0.5;
  PhysicsWorld world(l, lim);
  for (int i = 0; i < 100; ++i) {  // 0.2 s
    world.step(0.3, 0.0, 0.0, kDt);
  }
  EXPECT_NEAR(world.base().vx_mps, 0.1, 1e-3);  // 0.5 m/s^2 * 0.2 s
}

TEST(RobotPlant, JointsFollowUnderVelocityLimit_WhenCommandJumps) {
  SceneLayout l = test_room();
  RobotPlant plant(robots::kTiagoSpec, l, LidarConfig{});
  io::Command<double> cmd{};
  cmd.arm_q_rad = plant.state().arm_q_rad;
  cmd.torso_lift_m = plant.torso_lift_m();
  const double q0 = plant.arm_q(robots::kRight)[3];
  cmd.arm_q_rad[robots::kRight][3] = q0 - 1.0;
  plant.step(cmd, kDt, kDt);
  const double v = robots::kTiagoSpec.arms[robots::kRight].joints[3].max_velocity_radps;
  EXPECT_NEAR(plant.arm_q(robots::kRight)[3], q0 - v * kDt, 1e-12);
}

TEST(RobotPlant, GripperRisesWithTorso_WhenLiftCommanded) {
  RobotPlant plant(robots::kTiagoSpec, test_room(), LidarConfig{});
  const double z0 = plant.gripper_pose(robots::kLeft).translation.z();
  io::Command<double> cmd{};
  cmd.arm_q_rad = plant.state().arm_q_rad;
  cmd.torso_lift_m = 0.35;
  for (int i = 0; i < 3000; ++i) {  // 6 s at 0.07 m/s is enough for 0.35 m
    plant.step(cmd, kDt, (i + 1) * kDt);
  }
  EXPECT_NEAR(plant.torso_lift_m(), 0.35, 1e-9);
  EXPECT_NEAR(plant.gripper_pose(robots::kLeft).translation.z() - z0, 0.35, 1e-9);
}

}  // namespace
}  // namespace teleop::host_sim
