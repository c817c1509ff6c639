// LidarGuard (firmware/control/lidar_guard.hpp) on its own, fed by the mini-map builder as
// the core feeds it: which returns count (inside the guard distance from the footprint),
// walls and corners, no scan, the odometry between scans, and the off switch.

#include "firmware/control/lidar_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/minimap.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

constexpr double kFootprint = 0.3;
constexpr double kGuard = 0.5;
constexpr double kPi = 3.14159265358979323846;

template <class S>
struct Rig {
  MiniMapBuilder<S> minimap{kFootprint, 0.1, 0.3};
  LidarGuard<S> guard{kFootprint, kGuard};
  io::RangeScan<S> scan{};
  io::BaseState<S> odom{};

  Rig() {
    scan.count = 360;
    scan.angle_min_rad = math::from_double<S>(-kPi);
    scan.angle_increment_rad = math::from_double<S>(2.0 * kPi / 360.0);
    scan.range_max_m = math::from_double<S>(10.0);
    for (auto& r : scan.ranges_m) r = scan.range_max_m;
    scan.sequence = 1;
  }
  /// A straight wall whose nearest point from the base centre is at `dist_m` along
  /// `normal_rad` (ray k points at -pi + k deg).
  void wall(double normal_rad, double dist_m) {
    for (std::size_t k = 0; k < 360; ++k) {
      const double a = -kPi + static_cast<double>(k) * 2.0 * kPi / 360.0;
      const double c = std::cos(a - normal_rad);
      if (c > 1e-3) {
        const double r = dist_m / c;
        if (r < static_cast<double>(scan.ranges_m[k])) scan.ranges_m[k] = math::from_double<S>(r);
      }
    }
    ++scan.sequence;
  }
  GuardCone<S> step() { return guard.step(minimap.step(scan), scan.sequence, odom); }
};

Vec2<double> d2(const Vec2<double>& v) {
  return v;
}

TEST(LidarGuard, OpenSpaceIsFree) {
  Rig<double> rig;
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kFree);
}

TEST(LidarGuard, AReturnJustOutsideTheGuardDistanceDoesNotCount_JustInsideDoes) {
  Rig<double> rig;
  rig.wall(0.0, kFootprint + kGuard + 0.002);  // ahead, 2 mm beyond
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kFree);
  Rig<double> near;
  near.wall(0.0, kFootprint + kGuard - 0.002);
  const GuardCone<double> c = near.step();
  ASSERT_EQ(c.kind, GuardCone<double>::Kind::kCone);
  // Straight at it: the nearest returns are the ray ahead and the one 1 deg to the right (the
  // mini-map's nearest per 5 deg sector), so what remains is a slide of a few mm/s, outward.
  const Vec2<double> p = c.project({0.25, 0.0});
  EXPECT_LE(p[0], 1e-4);
  EXPECT_LT(std::hypot(p[0], p[1]), 0.005);
  EXPECT_EQ(c.project({-0.25, 0.0}), d2({-0.25, 0.0}));
}

TEST(LidarGuard, WallOnTheLeft_DrivingAlongItKeepsNearlyAllOfTheSpeed) {
  Rig<double> rig;
  rig.wall(kPi / 2.0, kFootprint + kGuard - 0.001);  // 1 mm inside the guard distance
  const GuardCone<double> c = rig.step();
  const Vec2<double> p = c.project({0.25, 0.0});
  EXPECT_GT(p[0], 0.24);  // the returns just ahead on the wall take off a little
  EXPECT_LE(p[1], 0.0);   // and never toward the wall
  const Vec2<double> in = c.project({0.0, 0.25});
  EXPECT_LE(in[1], 1e-4);
  EXPECT_LT(std::hypot(in[0], in[1]), 0.005);
  EXPECT_EQ(c.project({0.0, -0.25}), d2({0.0, -0.25}));  // away from it
}

TEST(LidarGuard, CornerAheadAndLeft_OnlyMovesAwayFromBothWalls) {
  Rig<double> rig;
  rig.wall(0.0, 0.7);
  rig.wall(kPi / 2.0, 0.7);
  const GuardCone<double> c = rig.step();
  ASSERT_EQ(c.kind, GuardCone<double>::Kind::kCone);
  for (const Vec2<double>& v : {Vec2<double>{0.25, 0.0}, Vec2<double>{0.0, 0.25},
                                Vec2<double>{0.2, 0.2}, Vec2<double>{0.25, -0.05}}) {
    const Vec2<double> p = c.project(v);
    EXPECT_LE(p[0], 1e-12);
    EXPECT_LE(p[1], 1e-12);
  }
  EXPECT_EQ(c.project({-0.2, -0.2}), d2({-0.2, -0.2}));
}

TEST(LidarGuard, ReturnsAllAround_BlockTranslation) {
  Rig<double> rig;
  rig.wall(0.0, 0.7);
  rig.wall(2.0 * kPi / 3.0, 0.7);
  rig.wall(-2.0 * kPi / 3.0, 0.7);
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kBlocked);
}

TEST(LidarGuard, NoScanBlocksTranslation) {
  Rig<double> rig;
  rig.scan.count = 0;
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kBlocked);
}

TEST(LidarGuard, OdometryBetweenScans_MovesTheReturnsCloser) {
  // GIVEN a wall 0.1 m beyond the guard distance ahead
  Rig<double> rig;
  rig.wall(0.0, kFootprint + kGuard + 0.1);
  ASSERT_EQ(rig.step().kind, GuardCone<double>::Kind::kFree);
  // WHEN the base drives 0.11 m toward it before the next scan THEN the guard acts
  rig.odom.x_m = 0.11;
  const GuardCone<double> c = rig.step();
  ASSERT_EQ(c.kind, GuardCone<double>::Kind::kCone);
  EXPECT_LE(c.project({0.25, 0.0})[0], 1e-4);
}

TEST(LidarGuard, OdometryTurnBetweenScans_RotatesTheConeIntoTheBaseFrame) {
  Rig<double> rig;
  rig.wall(0.0, 0.7);  // ahead at scan time
  rig.step();
  rig.odom.yaw_rad = kPi / 2.0;  // turned left in place: the wall is now on the right
  const GuardCone<double> c = rig.step();
  EXPECT_EQ(c.project({0.0, 0.25}), d2({0.0, 0.25}));  // away from it
  const Vec2<double> right = c.project({0.0, -0.25});
  EXPECT_NEAR(right[0], 0.0, 1e-12);
  EXPECT_NEAR(right[1], 0.0, 1e-12);
}

TEST(LidarGuard, TravelBeyondTheTrustedDistanceSinceTheScan_BlocksUntilTheNext) {
  Rig<double> rig;
  rig.step();
  rig.odom.x_m = -(kGuardScanTravelM + 0.01);
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kBlocked);
  ++rig.scan.sequence;  // a new scan from here
  EXPECT_EQ(rig.step().kind, GuardCone<double>::Kind::kFree);
}

TEST(LidarGuard, ZeroDistanceTurnsItOff_EvenWithoutAScan) {
  MiniMapBuilder<double> minimap(kFootprint, 0.1, 0.3);
  LidarGuard<double> off(kFootprint, 0.0);
  io::RangeScan<double> none{};
  EXPECT_EQ(off.step(minimap.step(none), 0, {}).kind, GuardCone<double>::Kind::kFree);
}

template <class S>
class LidarGuardTyped : public ::testing::Test {};
TYPED_TEST_SUITE(LidarGuardTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(LidarGuardTyped, CornerInEveryScalar_NothingTowardEitherWall) {
  using S = TypeParam;
  Rig<S> rig;
  rig.wall(0.0, 0.7);
  rig.wall(kPi / 2.0, 0.7);
  const GuardCone<S> c = rig.step();
  ASSERT_EQ(c.kind, GuardCone<S>::Kind::kCone);
  const Vec2<S> p = c.project({block_testing::c<S>(0.2), block_testing::c<S>(0.1)});
  EXPECT_LE(static_cast<double>(p[0]), 1e-4);
  EXPECT_LE(static_cast<double>(p[1]), 1e-4);
}

}  // namespace
}  // namespace teleop::control
