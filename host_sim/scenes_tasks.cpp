// The paper's four in-home care tasks (its Fig. 1): object organisation (no constraint),
// medication preparation (time-sensitive, five minutes), hydration (error-critical) and
// laundry (workload: the operator keeps pausing to talk). The robot starts at the origin
// facing +x; every placement lies inside the arms' comfortable workspace (docs/host_sim.md).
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

/// Both hands tucked in front of the body at world height z while driving.
Phase tuck(double z_m) {
  return phase(reach(kL, in_base(0.45, 0.2, z_m)), reach(kR, in_base(0.45, -0.2, z_m)));
}

Scene object_organization() {
  Scene s;
  s.name = "object_organization";
  s.group = "task";
  s.description =
      "gather four objects from two tables of different heights into the wall organiser";
  s.success_text = "all four objects are in organiser pockets";
  SceneLayout& l = s.layout;
  l.room = {{1.5, 0.2}, {2.5, 2.3}};
  l.furniture.push_back(table("table_high", 0.75, 0.0, 0.3, 0.5, 0.72));
  l.furniture.push_back(table("table_low", -0.1, -1.55, 0.5, 0.3, 0.45));
  l.furniture.push_back({"organiser", {{2.0, 2.45}, {0.9, 0.05}}, 1.3, {}});
  for (const double x : {1.25, 1.75, 2.25, 2.75}) {
    l.receptacles.push_back({"pocket_" + std::to_string(static_cast<int>(x * 100)),
                             {{x, 2.33}, {0.12, 0.07}},
                             0.85,
                             1.0});
  }
  l.torso_lift_m = 0.1;
  l.objects.push_back(item("spray", 0.60, 0.25, 0.72, 0.03, 0.05));
  l.objects.push_back(item("brush", 0.60, -0.25, 0.72, 0.03, 0.05));
  l.objects.push_back(item("sponge", 0.15, -1.33, 0.45, 0.03, 0.04));
  l.objects.push_back(item("soap", -0.35, -1.33, 0.45, 0.03, 0.04));
  s.max_seconds = 300.0;
  s.success = [](const SceneView& v) {
    for (const char* n : {"spray", "brush", "sponge", "soap"}) {
      if (!in(v, n, "pocket_")) {
        return false;
      }
    }
    return true;
  };
  s.plan = [] {
    Plan p;
    // Trip 1: the high table in front.
    pick_both(p, "spray", "brush");
    p.push_back(tuck(0.85));
    p.push_back(phase(drive(0.0, 1.0, kHalfPi)));
    p.push_back(phase(torso(0.2), look_at(point(Vec3(1.5, 2.33, 0.9))), drive(1.5, 1.7, kHalfPi)));
    place_both(p, "spray", Vec3(1.25, 2.33, 0.93), "brush", Vec3(1.75, 2.33, 0.93));
    // Trip 2: the low table behind.
    p.push_back(tuck(0.85));
    p.push_back(phase(drive(-0.1, 1.0, -kHalfPi)));
    p.push_back(
        phase(torso(0.0), look_at(point(Vec3(-0.1, -1.33, 0.45))), drive(-0.1, -0.72, -kHalfPi)));
    pick_both(p, "sponge", "soap");
    p.push_back(tuck(0.7));
    p.push_back(phase(drive(-0.1, 1.0, kHalfPi)));
    p.push_back(phase(torso(0.2), look_at(point(Vec3(2.5, 2.33, 0.9))), drive(2.5, 1.7, kHalfPi)));
    place_both(p, "sponge", Vec3(2.25, 2.33, 0.93), "soap", Vec3(2.75, 2.33, 0.93));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene medication_preparation() {
  Scene s;
  s.name = "medication_preparation";
  s.group = "task";
  s.description = "bring two medication bottles from two shelf levels to the marked region";
  s.success_text = "both bottles rest in the marked region within five minutes";
  SceneLayout& l = s.layout;
  l.room = {{0.5, 0.5}, {2.0, 2.0}};
  l.furniture.push_back(shelf("shelf", 0.72, 0.0, 0.2, 0.55, {0.45, 0.95}, 1.3));
  l.furniture.push_back(table("counter", 0.0, 2.05, 0.6, 0.3, 0.75));
  l.receptacles.push_back({"marked_region", {{0.0, 1.87}, {0.3, 0.09}}, 0.75, 0.8});
  l.torso_lift_m = 0.0;
  l.objects.push_back(item("pills_low", 0.58, -0.25, 0.45, 0.03, 0.06));
  l.objects.push_back(item("pills_high", 0.58, 0.25, 0.95, 0.03, 0.06));
  s.time_limit_s = 300.0;
  s.max_seconds = 300.0;
  s.success = [](const SceneView& v) {
    return v.t_s <= 300.0 && in(v, "pills_low", "marked_region") &&
           in(v, "pills_high", "marked_region");
  };
  s.plan = [] {
    Plan p;
    pick(p, kR, "pills_low", 0.08);
    p.push_back(phase(torso(0.35), reach(kR, in_base(0.45, -0.2, 0.85))));
    pick(p, kL, "pills_high", 0.08);
    p.push_back(tuck(1.0));
    p.push_back(phase(look_at(point(Vec3(0.0, 1.87, 0.8))), drive(0.0, 1.22, kHalfPi)));
    place_both(p, "pills_high", Vec3(-0.18, 1.87, 0.83), "pills_low", Vec3(0.18, 1.87, 0.83));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene hydration() {
  Scene s;
  s.name = "hydration";
  s.group = "task";
  s.description = "pour the blocks from a bottle into the mug without spilling, then put it back";
  s.success_text = "all ten blocks in the mug, no spill, the bottle back on the table";
  SceneLayout& l = s.layout;
  l.room = {{1.0, 0.0}, {2.0, 1.8}};
  l.furniture.push_back(table("table", 0.75, 0.0, 0.3, 0.6, 0.6));
  l.torso_lift_m = 0.1;
  ObjectSpec bottle = item("bottle", 0.58, -0.38, 0.6, 0.03, 0.08, ObjectKind::kBottle);
  bottle.blocks = 10;
  l.objects.push_back(bottle);
  l.objects.push_back(item("mug", 0.62, -0.14, 0.6, 0.05, 0.05, ObjectKind::kMug));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) {
    const ObjectState* m = v.objects.find("mug");
    return m->blocks == 10 && v.objects.errors().spills == 0 && in(v, "bottle", "table");
  };
  s.plan = [] {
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
    place(p, kR, "bottle", Vec3(0.58, -0.38, 0.6 + 0.08 + 0.02), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene laundry() {
  Scene s;
  s.name = "laundry";
  s.group = "task";
  s.description = "put three clothes into the basket and carry it to the table, while talking";
  s.success_text = "all clothes in the basket and the basket on table_high";
  SceneLayout& l = s.layout;
  l.room = {{1.0, 0.5}, {2.2, 2.0}};
  l.furniture.push_back(table("sofa_table", 0.75, 0.0, 0.3, 0.6, 0.5));
  l.furniture.push_back(table("table_high", 2.0, 1.8, 0.4, 0.3, 0.65));
  l.torso_lift_m = 0.1;
  l.objects.push_back(item("shirt", 0.58, -0.40, 0.5, 0.04, 0.02));
  l.objects.push_back(item("sock", 0.52, -0.30, 0.5, 0.03, 0.015));
  l.objects.push_back(item("towel", 0.58, 0.28, 0.5, 0.04, 0.02));
  ObjectSpec basket = item("basket", 0.62, -0.06, 0.5, 0.12, 0.08, ObjectKind::kBasket);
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
  s.plan = [] {
    Plan p;
    const Vec3 drop_r(0.62, -0.08, 0.72);
    const Vec3 drop_l(0.62, 0.0, 0.72);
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
    p.push_back(phase(reach(kR, in_base(0.45, -0.15, 0.85)), drive(0.0, 1.1, kHalfPi)));
    p.push_back(phase(converse(2.0, 5.0)));
    p.push_back(phase(torso(0.3), look_at(point(Vec3(2.15, 1.72, 0.8))), drive(2.0, 1.1, kHalfPi)));
    place(p, kR, "basket", Vec3(2.15, 1.72, 0.75 + 0.08 + 0.02), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}
}  // namespace

void add_task_scenes(std::vector<Scene>& out) {
  out.push_back(object_organization());
  out.push_back(medication_preparation());
  out.push_back(hydration());
  out.push_back(laundry());
}

}  // namespace teleop::host_sim
