// The paper's four in-home care tasks (its Fig. 1): object organisation (no constraint),
// medication preparation (time-sensitive, five minutes), hydration (error-critical) and
// laundry (workload: the operator keeps pausing to talk). The robot starts at the origin
// facing +x; every placement lies inside the arms' comfortable workspace (docs/host_sim.md),
// written as fit.pick(TIAGo's, G1's) where the two robots' reaches differ (scene_fit.hpp).
#include <cmath>

#include "host_sim/scene_builders.hpp"

namespace teleop::host_sim {

namespace {
using namespace build;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;
constexpr double kHalfPi = M_PI / 2.0;

bool in(const SceneView& v, const char* name, const std::string& support_prefix) {
  const ObjectState* o = v.objects.find(name);
  return o != nullptr && o->where != Where::kHeld &&
         o->support.compare(0, support_prefix.size(), support_prefix) == 0;
}

/// Picks `left_obj` with the left hand and `right_obj` with the right (one phase list).
void pick_both(Plan& p, const std::string& left_obj, const std::string& right_obj) {
  p.push_back(phase(look_at(object_point(right_obj)),
                    reach(kL, object_point(left_obj, Vec3(0, 0, 0.12))),
                    reach(kR, object_point(right_obj, Vec3(0, 0, 0.12)))));
  p.push_back(
      phase(reach(kL, object_point(left_obj), true), reach(kR, object_point(right_obj), true)));
  p.push_back(phase(grip(kL, true), grip(kR, true)));
  p.push_back(phase(reach(kL, from_object_once(left_obj, Vec3(0, 0, 0.10))),
                    reach(kR, from_object_once(right_obj, Vec3(0, 0, 0.10)))));
}

/// Places both held objects with their centres at the given points.
void place_both(Plan& p, const std::string& left_obj, const Vec3& left_at,
                const std::string& right_obj, const Vec3& right_at) {
  p.push_back(phase(look_at(point(0.5 * (left_at + right_at))),
                    reach(kL, carry_to(kL, left_obj, left_at + Vec3(0, 0, 0.08))),
                    reach(kR, carry_to(kR, right_obj, right_at + Vec3(0, 0, 0.08)))));
  p.push_back(phase(reach(kL, carry_to(kL, left_obj, left_at), true),
                    reach(kR, carry_to(kR, right_obj, right_at), true)));
  p.push_back(phase(grip(kL, false), grip(kR, false)));
  p.push_back(phase(reach(kL, hand_offset_once(kL, Vec3(0, 0, 0.10)), true),
                    reach(kR, hand_offset_once(kR, Vec3(0, 0, 0.10)), true)));
}

/// Both hands tucked in front of the body at world height z while driving (G1: 0.30 m
/// ahead, where its arms are comfortable).
Phase tuck(const SceneFit& f, double z_m) {
  const double ahead = f.pick(0.45, 0.30);
  return phase(reach(kL, in_base(ahead, 0.2, z_m)), reach(kR, in_base(ahead, -0.2, z_m)));
}

Scene object_organization(const SceneFit& f) {
  Scene s;
  s.name = "object_organization";
  s.group = "task";
  s.description =
      "gather four objects from two tables of different heights into the wall organiser";
  s.success_text = "all four objects are in organiser pockets";
  SceneLayout& l = s.layout;
  l.room = {{1.5, 0.2}, {2.5, 2.3}};
  // G1: the high table 0.12 m nearer (near edge 0.33 m from where it starts), both within
  // its fixed shoulders' reach, 0.05 m apart in height: the low one it drives up to, where
  // the LiDAR guard holds its footprint 0.1 m off, so it reaches there 0.41 m ahead only.
  const double high = f.pick(0.72, 1.0);
  const double low = f.pick(0.45, 0.95);
  l.furniture.push_back(table("table_high", f.pick(0.75, 0.63), 0.0, 0.3, 0.5, high));
  l.furniture.push_back(table("table_low", -0.1, -1.55, 0.5, 0.3, low));
  l.furniture.push_back({"organiser", {{2.0, 2.45}, {0.9, 0.05}}, 1.3, {}});
  for (const double x : {1.25, 1.75, 2.25, 2.75}) {
    l.receptacles.push_back({"pocket_" + std::to_string(static_cast<int>(x * 100)),
                             {{x, 2.33}, {0.12, 0.07}},
                             0.85,
                             1.0});
  }
  l.torso_lift_m = 0.1;
  l.objects.push_back(item("spray", f.pick(0.60, 0.37), f.pick(0.25, 0.20), high, 0.03, 0.05));
  l.objects.push_back(item("brush", f.pick(0.60, 0.37), f.pick(-0.25, -0.20), high, 0.03, 0.05));
  l.objects.push_back(item("sponge", f.pick(0.15, 0.05), f.pick(-1.33, -1.27), low, 0.03, 0.04));
  l.objects.push_back(item("soap", f.pick(-0.35, -0.25), f.pick(-1.33, -1.27), low, 0.03, 0.04));
  s.max_seconds = 300.0;
  s.success = [](const SceneView& v) {
    for (const char* n : {"spray", "brush", "sponge", "soap"}) {
      if (!in(v, n, "pocket_")) {
        return false;
      }
    }
    return true;
  };
  // G1 stops 0.35 m from the pockets (TIAGo 0.63 m) and drives to 0.375 m from the low
  // table, until the guard holds it (about 0.39 m); it first sidesteps away from the high
  // table, 0.03 m from its footprint.
  const double at_wall = f.pick(1.7, 1.98);
  const double at_low = f.pick(-0.72, -0.875);
  const double away_x = f.pick(0.0, -0.1);
  const double tuck_z = f.pick(0.85, 1.0);
  const double tuck_low_z = f.pick(0.7, 1.0);
  s.plan = [f, at_wall, at_low, away_x, tuck_z, tuck_low_z] {
    Plan p;
    // Trip 1: the high table in front.
    pick_both(p, "spray", "brush");
    p.push_back(tuck(f, tuck_z));
    p.push_back(phase(drive(away_x, 1.0, kHalfPi)));
    p.push_back(
        with_torso(f, 0.2, look_at(point(Vec3(1.5, 2.33, 0.9))), drive(1.5, at_wall, kHalfPi)));
    place_both(p, "spray", Vec3(1.25, 2.33, 0.93), "brush", Vec3(1.75, 2.33, 0.93));
    // Trip 2: the low table behind.
    p.push_back(tuck(f, tuck_z));
    p.push_back(phase(drive(-0.1, 1.0, -kHalfPi)));
    p.push_back(
        with_torso(f, 0.0, look_at(point(Vec3(-0.1, -1.33, 0.45))), drive(-0.1, at_low, -kHalfPi)));
    pick_both(p, "sponge", "soap");
    p.push_back(tuck(f, tuck_low_z));
    p.push_back(phase(drive(-0.1, 1.0, kHalfPi)));
    p.push_back(
        with_torso(f, 0.2, look_at(point(Vec3(2.5, 2.33, 0.9))), drive(2.5, at_wall, kHalfPi)));
    place_both(p, "sponge", Vec3(2.25, 2.33, 0.93), "soap", Vec3(2.75, 2.33, 0.93));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene medication_preparation(const SceneFit& f) {
  Scene s;
  s.name = "medication_preparation";
  s.group = "task";
  s.description = "bring two medication bottles from two shelf levels to the marked region";
  s.success_text = "both bottles rest in the marked region within five minutes";
  SceneLayout& l = s.layout;
  l.room = {{0.5, 0.5}, {2.0, 2.0}};
  // G1 (no lift): shelf levels 0.23 m apart within its reach, the shelf 0.17 m nearer; the
  // counter at 0.95 m and the region at its near edge; it drives to 0.375 m from the
  // counter, until the LiDAR guard holds its footprint 0.1 m off, and places 0.41 m ahead.
  const double low = f.pick(0.45, 0.82);
  const double high = f.pick(0.95, 1.05);
  const double counter = f.pick(0.75, 0.95);
  const double region_y = f.pick(1.87, 1.84);
  l.furniture.push_back(shelf("shelf", f.pick(0.72, 0.55), 0.0, 0.2, 0.55, {low, high}, 1.3));
  l.furniture.push_back(table("counter", 0.0, 2.05, 0.6, 0.3, counter));
  l.receptacles.push_back(
      {"marked_region", {{0.0, region_y}, {0.3, 0.09}}, counter, f.pick(0.8, 1.0)});
  l.torso_lift_m = 0.0;
  l.objects.push_back(item("pills_low", f.pick(0.58, 0.38), f.pick(-0.25, -0.20), low, 0.03, 0.06));
  l.objects.push_back(item("pills_high", f.pick(0.58, 0.38), f.pick(0.25, 0.20), high, 0.03, 0.06));
  s.time_limit_s = 300.0;
  s.max_seconds = 300.0;
  s.success = [](const SceneView& v) {
    return v.t_s <= 300.0 && in(v, "pills_low", "marked_region") &&
           in(v, "pills_high", "marked_region");
  };
  const Vec3 hold = f.pick(Vec3(0.45, -0.2, 0.85), Vec3(0.30, -0.2, 1.0));
  const double stop_y = f.pick(1.22, 1.375);
  const double place_x = f.pick(0.18, 0.15);
  const double place_y = f.pick(1.87, 1.77);
  const double place_z = f.pick(0.83, 1.03);
  s.plan = [f, hold, stop_y, place_x, place_y, place_z] {
    Plan p;
    pick(p, kR, "pills_low", 0.08);
    p.push_back(with_torso(f, 0.35, reach(kR, in_base(hold.x(), hold.y(), hold.z()))));
    pick(p, kL, "pills_high", 0.08);
    p.push_back(tuck(f, f.pick(1.0, 1.05)));
    p.push_back(phase(look_at(point(Vec3(0.0, 1.87, 0.8))), drive(0.0, stop_y, kHalfPi)));
    place_both(p, "pills_high", Vec3(-place_x, place_y, place_z), "pills_low",
               Vec3(place_x, place_y, place_z));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene hydration(const SceneFit& f) {
  Scene s;
  s.name = "hydration";
  s.group = "task";
  s.description = "pour the blocks from a bottle into the mug without spilling, then put it back";
  s.success_text = "all ten blocks in the mug, no spill, the bottle back on the table";
  SceneLayout& l = s.layout;
  l.room = {{1.0, 0.0}, {2.0, 1.8}};
  const double t = f.pick(0.6, 0.85);
  const Vec2d at{f.pick(0.58, 0.37), f.pick(-0.38, -0.26)};
  l.furniture.push_back(table("table", f.pick(0.75, 0.63), 0.0, 0.3, 0.6, t));
  l.torso_lift_m = 0.1;
  ObjectSpec bottle = item("bottle", at.x, at.y, t, 0.03, 0.08, ObjectKind::kBottle);
  bottle.blocks = 10;
  l.objects.push_back(bottle);
  l.objects.push_back(
      item("mug", f.pick(0.62, 0.40), f.pick(-0.14, -0.06), t, 0.05, 0.05, ObjectKind::kMug));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) {
    const ObjectState* m = v.objects.find("mug");
    return m->blocks == 10 && v.objects.errors().spills == 0 && in(v, "bottle", "table");
  };
  s.plan = [at, t] {
    Plan p;
    pick(p, kR, "bottle", 0.12);
    // Bring the mouth over the mug, then tip toward it while keeping the mouth there.
    p.push_back(
        phase(look_at(object_point("mug")), reach(kR, pour_over(kR, "bottle", "mug", 0.10))));
    p.push_back(phase(
        rotate_hand(kR, Vec3(1, 0, 0), -2.2, 0.5, pour_over(kR, "bottle", "mug", 0.05),
                    [](const Observation& o) { return o.objects->find("bottle")->blocks == 0; })));
    p.push_back(
        phase(rotate_hand(kR, Vec3(1, 0, 0), 2.0, 0.6, hand_here(kR), [](const Observation& o) {
          return tilt_rad(*o.objects->find("bottle")) < 0.25;
        })));
    place(p, kR, "bottle", Vec3(at.x, at.y, t + 0.08 + 0.02), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene laundry(const SceneFit& f) {
  Scene s;
  s.name = "laundry";
  s.group = "task";
  s.description = "put three clothes into the basket and carry it to the table, while talking";
  s.success_text = "all clothes in the basket and the basket on table_high";
  SceneLayout& l = s.layout;
  l.room = {{1.0, 0.5}, {2.2, 2.0}};
  // G1: the sofa table 0.12 m nearer and 0.4 m higher, within its fixed shoulders' reach.
  const double sofa = f.pick(0.5, 0.90);
  l.furniture.push_back(table("sofa_table", f.pick(0.75, 0.63), 0.0, 0.3, 0.6, sofa));
  l.furniture.push_back(table("table_high", 2.0, f.pick(1.8, 1.75), 0.4, 0.3, f.pick(0.65, 0.85)));
  l.torso_lift_m = 0.1;
  l.objects.push_back(item("shirt", f.pick(0.58, 0.36), f.pick(-0.40, -0.22), sofa, 0.04, 0.02));
  l.objects.push_back(item("sock", f.pick(0.52, 0.37), f.pick(-0.30, -0.32), sofa, 0.03, 0.015));
  l.objects.push_back(item("towel", f.pick(0.58, 0.37), f.pick(0.28, 0.22), sofa, 0.04, 0.02));
  ObjectSpec basket =
      item("basket", f.pick(0.62, 0.41), f.pick(-0.06, 0.0), sofa, 0.12, 0.08, ObjectKind::kBasket);
  basket.handles_m = {{0.0, 0.0}};
  basket.handle_z_m = 0.12;
  l.objects.push_back(basket);
  s.max_seconds = 300.0;
  s.success = [](const SceneView& v) {
    for (const char* n : {"shirt", "sock", "towel"}) {
      if (!in(v, n, "basket")) {
        return false;
      }
    }
    return in(v, "basket", "table_high");
  };
  // The drops 0.06 m above the basket's rim. G1 drives along 0.12 m off the high table's
  // near edge (outside the LiDAR guard's 0.1 m), then up to it until the guard holds it, and
  // puts the basket 0.41 m ahead, its centre 2 cm inside the edge.
  const Vec3 drop_r = f.pick(Vec3(0.62, -0.08, 0.72), Vec3(0.40, -0.07, 1.10));
  const Vec3 drop_l = f.pick(Vec3(0.62, 0.0, 0.72), Vec3(0.40, 0.07, 1.10));
  const Vec3 carry = f.pick(Vec3(0.45, -0.15, 0.85), Vec3(0.30, -0.15, 1.08));
  const double away_x = f.pick(0.0, -0.1);
  const double stop_y = f.pick(1.1, 1.03);
  const Vec3 put =
      f.pick(Vec3(2.15, 1.72, 0.75 + 0.08 + 0.02), Vec3(2.15, 1.47, 0.85 + 0.08 + 0.04));
  s.plan = [f, drop_r, drop_l, carry, away_x, stop_y, put] {
    Plan p;
    pick(p, kR, "shirt", 0.15);
    place(p, kR, "shirt", drop_r, 0.05);
    p.push_back(phase(converse(2.0, 6.0)));
    pick(p, kL, "towel", 0.15);
    place(p, kL, "towel", drop_l, 0.05);
    p.push_back(phase(converse(2.0, 6.0)));
    pick(p, kR, "sock", 0.15);
    place(p, kR, "sock", drop_r, 0.05);
    p.push_back(phase(converse(3.0, 8.0), pause_arm(kL)));
    // Carry the basket by its handle to the high table.
    pick(p, kR, "basket", 0.12);
    p.push_back(
        phase(reach(kR, in_base(carry.x(), carry.y(), carry.z())), drive(away_x, stop_y, kHalfPi)));
    p.push_back(phase(converse(2.0, 5.0)));
    p.push_back(
        with_torso(f, 0.3, look_at(point(Vec3(2.15, 1.72, 0.8))), drive(2.0, stop_y, kHalfPi)));
    if (f.g1()) {
      p.push_back(phase(drive(2.0, 1.075, kHalfPi)));
    }
    place(p, kR, "basket", put, 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}
}  // namespace

void add_task_scenes(const SceneFit& fit, std::vector<Scene>& out) {
  out.push_back(object_organization(fit));
  out.push_back(medication_preparation(fit));
  out.push_back(hydration(fit));
  out.push_back(laundry(fit));
}

}  // namespace teleop::host_sim
