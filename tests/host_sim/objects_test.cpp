// The object rules: grasp within capture distance, failed grasp, release onto the surface
// below (table, basket) or the floor (an error), knock-over by a fast empty gripper, and the
// bottle's blocks: into the mug when it is below the mouth, else spills.
#include "host_sim/objects.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "firmware/robots/tiago.hpp"
#include "host_sim/scene_builders.hpp"

namespace teleop::host_sim {
namespace {

constexpr std::size_t kR = robots::kRight;
constexpr double kDt = 0.002;

SceneLayout empty_room() {
  SceneLayout l;
  l.room = {{0.0, 0.0}, {3.0, 3.0}};
  return l;
}

/// Where the right gripper is at the home pose.
Vec3 home_gripper() {
  RobotPlant p(robots::kTiagoSpec, empty_room(), LidarConfig{});
  return p.gripper_pose(kR).translation;
}

io::Command<double> hold(const RobotPlant& p, bool right_closed) {
  io::Command<double> c{};
  c.arm_q_rad = p.state().arm_q_rad;
  c.torso_lift_m = p.torso_lift_m();
  c.gripper_closed[kR] = right_closed;
  return c;
}

/// A test bench: the plant and the objects of `layout`, stepped together. Furniture must stay
/// clear of the base's footprint (0.3 m around the origin), or Box2D pushes the base away.
struct Bench {
  explicit Bench(const SceneLayout& l) : plant(robots::kTiagoSpec, l, LidarConfig{}), objects(l) {}
  void tick(const io::Command<double>& c) {
    t += kDt;
    plant.step(c, kDt, t);
    objects.update(plant, c, kDt);
  }
  RobotPlant plant;
  ObjectWorld objects;
  double t = 0.0;
};

TEST(Objects, GraspsAndCarries_WhenClosedWithinCaptureDistance) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.05));
  l.objects.push_back(build::item("cup", g.x() + 0.02, g.y(), g.z() - 0.05, 0.03, 0.05));
  Bench b(l);
  ASSERT_EQ(b.objects.find("cup")->support, "table");
  b.tick(hold(b.plant, true));
  EXPECT_EQ(b.objects.find("cup")->where, Where::kHeld);
  EXPECT_EQ(b.objects.held_object(kR), 0);
  // Moving the arm carries the cup with the gripper.
  auto q = b.plant.arm_q(kR);
  q[1] += 0.2;
  b.plant.set_arm_q(kR, q);
  b.tick(hold(b.plant, true));
  const Vec3 moved = b.plant.gripper_pose(kR).translation;
  EXPECT_NEAR((b.objects.find("cup")->position - moved).norm(), 0.02, 1e-6);
  EXPECT_EQ(b.objects.errors().total(), 0);
}

TEST(Objects, FailedGrasp_WhenClosedNearButOutsideCapture) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.05));
  l.objects.push_back(build::item("cup", g.x() + 0.09, g.y(), g.z() - 0.05, 0.03, 0.05));
  Bench b(l);
  b.tick(hold(b.plant, true));
  EXPECT_EQ(b.objects.find("cup")->where, Where::kResting);
  EXPECT_EQ(b.objects.errors().failed_grasps, 1);
}

TEST(Objects, NoError_WhenClosedFarFromEverything) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.objects.push_back(build::item("cup", g.x() + 1.0, g.y(), 0.0, 0.03, 0.05));
  Bench b(l);
  b.tick(hold(b.plant, true));
  EXPECT_EQ(b.objects.errors().total(), 0);
}

TEST(Objects, ReleasesOntoTableBelow_WhenOpenedAboveIt) {
  // GIVEN a cup grasped from a wide table and lifted by raising the torso 0.1 m
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.05));
  l.objects.push_back(build::item("cup", g.x(), g.y(), g.z() - 0.05, 0.03, 0.05));
  Bench b(l);
  b.tick(hold(b.plant, true));
  ASSERT_EQ(b.objects.find("cup")->where, Where::kHeld);
  b.plant.set_torso_lift(b.plant.torso_lift_m() + 0.1);
  b.tick(hold(b.plant, true));
  EXPECT_NEAR(b.objects.find("cup")->position.z(), g.z() + 0.1, 1e-9);
  // WHEN the gripper opens THEN the cup lands on the table, no error
  b.tick(hold(b.plant, false));
  const ObjectState* cup = b.objects.find("cup");
  EXPECT_EQ(cup->where, Where::kResting);
  EXPECT_EQ(cup->support, "table");
  EXPECT_NEAR(cup->position.z(), g.z(), 1e-9);
  EXPECT_EQ(b.objects.errors().total(), 0);
}

TEST(Objects, DropsInBasket_WhenOpenedOverIt) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.3));
  l.objects.push_back(build::item("sock", g.x(), g.y(), g.z() - 0.02, 0.03, 0.02));
  l.objects.push_back(
      build::item("basket", g.x(), g.y() + 0.02, g.z() - 0.3, 0.12, 0.08, ObjectKind::kBasket));
  Bench b(l);
  b.tick(hold(b.plant, true));
  b.tick(hold(b.plant, false));
  const ObjectState* sock = b.objects.find("sock");
  EXPECT_EQ(sock->where, Where::kInBasket);
  EXPECT_EQ(sock->support, "basket");
  EXPECT_NEAR(sock->position.z(), g.z() - 0.3 + 0.02, 1e-9);  // on the basket's bottom
}

TEST(Objects, FallsToFloorAndCountsFailedRelease_WhenNothingBelow) {
  // GIVEN a cup grasped from a small stand, then carried off it by a shoulder turn
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("stand", g.x(), g.y(), 0.04, 0.04, g.z() - 0.05));
  l.objects.push_back(build::item("cup", g.x(), g.y(), g.z() - 0.05, 0.03, 0.05));
  Bench b(l);
  b.tick(hold(b.plant, true));
  auto q = b.plant.arm_q(kR);
  q[0] += 0.6;
  b.plant.set_arm_q(kR, q);
  b.tick(hold(b.plant, true));
  // WHEN it is released over the floor THEN it falls there: a failed release
  b.tick(hold(b.plant, false));
  EXPECT_EQ(b.objects.find("cup")->where, Where::kOnFloor);
  EXPECT_NEAR(b.objects.find("cup")->position.z(), 0.05, 1e-9);
  EXPECT_EQ(b.objects.errors().failed_releases, 1);
}

TEST(Objects, KnockedOver_WhenEmptyGripperSweepsThroughFast) {
  // GIVEN a wide object around the gripper and an arm commanded to swing at full speed
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.1));
  l.objects.push_back(build::item("vase", g.x(), g.y(), g.z() - 0.1, 0.25, 0.3));
  Bench b(l);
  io::Command<double> c = hold(b.plant, false);
  c.arm_q_rad[kR][0] += 1.0;  // shoulder swing: the hand sweeps at ~1 m/s
  for (int i = 0; i < 50; ++i) {
    b.tick(c);
  }
  EXPECT_GT(b.plant.gripper_speed(kR), 0.5);
  EXPECT_EQ(b.objects.find("vase")->where, Where::kKnocked);
  EXPECT_EQ(b.objects.errors().knocked_over, 1);
}

TEST(Objects, NotKnocked_WhenEmptyGripperMovesSlowly) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("table", g.x(), g.y(), 0.1, 0.1, g.z() - 0.1));
  l.objects.push_back(build::item("vase", g.x(), g.y(), g.z() - 0.1, 0.25, 0.3));
  Bench b(l);
  io::Command<double> c = hold(b.plant, false);
  for (int i = 0; i < 250; ++i) {
    c.arm_q_rad[kR][0] += 0.0004;  // 0.2 rad/s at the shoulder: a slow push
    b.tick(c);
  }
  EXPECT_EQ(b.objects.find("vase")->where, Where::kResting);
  EXPECT_EQ(b.objects.errors().total(), 0);
}

/// The bottle in the right gripper, then the shoulder turned so the bottle tips past the
/// pour threshold; returns the bench after `seconds` of pouring.
struct PourRun {
  Vec3 mouth;
  int spills;
  int in_mug;
};

PourRun pour(const std::optional<Vec3>& mug_rim_centre, double seconds) {
  const Vec3 g = home_gripper();
  SceneLayout l = empty_room();
  l.furniture.push_back(build::table("stand", g.x(), g.y(), 0.04, 0.04, g.z() - 0.08));
  ObjectSpec bottle =
      build::item("bottle", g.x(), g.y(), g.z() - 0.08, 0.03, 0.08, ObjectKind::kBottle);
  bottle.blocks = 10;
  l.objects.push_back(bottle);
  if (mug_rim_centre) {
    // A wide mug on a stool, its rim just below the mouth.
    const Vec3& r = *mug_rim_centre;
    l.furniture.push_back(build::table("stool", r.x(), r.y(), 0.05, 0.05, r.z() - 0.1));
    l.objects.push_back(build::item("mug", r.x(), r.y(), r.z() - 0.1, 0.1, 0.05, ObjectKind::kMug));
  }
  Bench b(l);
  b.tick(hold(b.plant, true));
  auto q = b.plant.arm_q(kR);
  q[1] += 1.5;  // tips the bottle ~1.5 rad (> 1.4 rad threshold)
  b.plant.set_arm_q(kR, q);
  const int ticks = static_cast<int>(seconds / kDt);
  io::Command<double> c = hold(b.plant, true);
  for (int i = 0; i < ticks; ++i) {
    b.tick(c);
  }
  const ObjectState* bo = b.objects.find("bottle");
  PourRun r;
  r.mouth = bo->position + bo->rotation * Vec3(0, 0, bo->spec.half_height_m);
  r.spills = b.objects.errors().spills;
  const ObjectState* m = b.objects.find("mug");
  r.in_mug = m == nullptr ? 0 : m->blocks;
  EXPECT_GT(tilt_rad(*bo), 1.4);
  return r;
}

TEST(Objects, BlocksSpill_WhenBottleTippedWithNoMugBelow) {
  const PourRun r = pour(std::nullopt, 1.1);
  EXPECT_EQ(r.spills, 4);  // one block per 0.25 s
  EXPECT_EQ(r.in_mug, 0);
}

TEST(Objects, BlocksLandInMug_WhenMugBelowTheMouth) {
  // Find where the mouth ends up, then put the mug's rim 5 cm below it.
  const Vec3 mouth = pour(std::nullopt, 0.01).mouth;
  const PourRun r = pour(Vec3(mouth.x(), mouth.y(), mouth.z() - 0.05), 3.0);
  EXPECT_EQ(r.spills, 0);
  EXPECT_EQ(r.in_mug, 10);
}

TEST(Objects, TwoHandedBasketStays_WhenOnlyOneHandHolds) {
  RobotPlant probe(robots::kTiagoSpec, empty_room(), LidarConfig{});
  const Vec3 gl = probe.gripper_pose(robots::kLeft).translation;
  const Vec3 gr = probe.gripper_pose(kR).translation;
  SceneLayout l = empty_room();
  const Vec3 c = 0.5 * (gl + gr);
  l.furniture.push_back(build::table("table", c.x(), c.y(), 0.1, 0.1, c.z() - 0.1));
  ObjectSpec basket =
      build::item("basket", c.x(), c.y(), c.z() - 0.1, 0.2, 0.1, ObjectKind::kBasket);
  basket.handles_m = {{gl.x() - c.x(), gl.y() - c.y()}, {gr.x() - c.x(), gr.y() - c.y()}};
  basket.handle_z_m = 0.0;
  basket.hands_needed = 2;
  l.objects.push_back(basket);
  Bench b(l);
  b.tick(hold(b.plant, true));  // right hand only
  EXPECT_EQ(b.objects.find("basket")->where, Where::kResting);
  io::Command<double> both = hold(b.plant, true);
  both.gripper_closed[robots::kLeft] = true;
  b.tick(both);
  EXPECT_EQ(b.objects.find("basket")->where, Where::kHeld);
}

}  // namespace
}  // namespace teleop::host_sim
