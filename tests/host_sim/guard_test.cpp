// The LiDAR guard in the simulated home: the operator holds the left pad into a wall, then
// into a corner, then away. The simulated LiDAR scans at 15 Hz and the base brakes within
// its own acceleration limit, so the guard acts on the odometry between scans and the base
// stops at most its braking distance plus one tick's travel inside the guard distance;
// it never touches a wall, slides along it, and backs out freely.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "firmware/profiles/tiago_profile.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::host_sim {
namespace {

constexpr double kEastWall = 1.2;   // x of the east wall [m]
constexpr double kNorthWall = 1.2;  // y of the north wall [m]

/// A bare room; the robot at the origin facing +x (east), 0.9 m of clearance to the east
/// and north walls.
Scene corner_room() {
  Scene s;
  s.name = "guard_corner";
  s.group = "test";
  s.layout.room = {{0.2, 0.2}, {1.0, 1.0}};
  s.max_seconds = 30.0;
  s.success = [](const SceneView&) { return false; };
  return s;
}

/// Holds the left pad (clicked) at a direction that changes with time; everything else at
/// rest, tracked, a new sample every tick.
class PadOperator final : public Operator {
 public:
  struct Leg {
    double until_s;
    double pad_x, pad_y;  ///< pad right, pad up (= base forward)
  };
  explicit PadOperator(std::vector<Leg> legs) : legs_(std::move(legs)) {}

  void sample(const Observation& obs, io::OperatorInput<double>& in) override {
    ++in.sequence;
    in.head.tracked = true;
    in.head.pose.position_m = {0.0, 1.6, 0.0};
    in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < 2; ++i) {
      in.hands[i].pose.tracked = true;
      in.hands[i].pose.pose.position_m = {i == 0 ? -0.2 : 0.2, 1.1, -0.3};
      in.hands[i].pose.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
    }
    const auto leg =
        std::find_if(legs_.begin(), legs_.end(), [&](const Leg& l) { return obs.t_s < l.until_s; });
    done_ = leg == legs_.end();
    in.hands[0].pad =
        done_ ? std::array<double, 2>{} : std::array<double, 2>{leg->pad_x, leg->pad_y};
    in.hands[0].pad_pressed = !done_;
  }
  bool finished() const override { return done_; }

 private:
  std::vector<Leg> legs_;
  bool done_ = false;
};

struct Clearances {
  double east = 1e9, north = 1e9;  ///< least clearance from the footprint [m]
};

TEST(GuardInSim, IntoAWall_IntoTheCorner_AndOut_NeverCloserThanTheGuardAllows) {
  const Scene scene = corner_room();
  const control::ControlParams& p = profiles::kTiagoParams;
  const robots::BaseSpec& base = robots::kTiagoSpec.base;
  const double g = p.guard_distance_m;
  const double r = base.footprint_radius_m;
  const double v = p.base_max_linear_mps;
  const double tick_travel = v / p.tick_rate_hz;
  const double braking = v * v / (2.0 * base.max_accel_mps2);
  // Legs: 6 s into the east wall; 6 s forward-left (into it, sliding north into the
  // corner); 4 s into the corner; 3 s back out to the south-west.
  auto op = std::make_unique<PadOperator>(std::vector<PadOperator::Leg>{
      {6.0, 0.0, 1.0}, {12.0, -0.7, 0.7}, {16.0, -0.7, 0.7}, {19.0, 0.7, -0.7}});
  Simulation sim(scene, make_core_controller("tiago", 0.0), std::move(op),
                 RunOptions{20.0, 1, 0.0, false});
  Clearances least;
  double y_when_wall_reached = 0.0;
  double x_at_corner = 0.0, y_at_corner = 0.0;
  bool guard_seen = false;
  while (sim.step()) {
    const PlanarState b = sim.plant().world().base();
    least.east = std::min(least.east, kEastWall - b.x_m - r);
    least.north = std::min(least.north, kNorthWall - b.y_m - r);
    guard_seen = guard_seen || sim.status().guard_active;
    if (sim.t_s() <= 6.0) y_when_wall_reached = b.y_m;
    if (sim.t_s() <= 16.0) {
      x_at_corner = b.x_m;
      y_at_corner = b.y_m;
    }
  }
  const PlanarState end = sim.plant().world().base();
  EXPECT_TRUE(guard_seen);
  EXPECT_EQ(sim.errors().collisions, 0);
  // The base stops near the guard distance, inside it by at most its braking distance (its
  // own deceleration after the command is cut) and one tick.
  EXPECT_GE(least.east, g - braking - tick_travel);
  EXPECT_GE(least.north, g - braking - tick_travel);
  EXPECT_LT(least.east, g + 0.02);  // it did get there
  // Along the wall it slid north into the corner, which holds it on both sides.
  EXPECT_GT(y_at_corner - y_when_wall_reached, 0.5);
  EXPECT_LT(kEastWall - x_at_corner - r, g + 0.02);
  EXPECT_LT(kNorthWall - y_at_corner - r, g + 0.02);
  // Backing away is never restricted: 3 s at up to 0.25 m/s diagonal.
  EXPECT_LT(end.x_m, x_at_corner - 0.3);
  EXPECT_LT(end.y_m, y_at_corner - 0.3);
}

}  // namespace
}  // namespace teleop::host_sim
