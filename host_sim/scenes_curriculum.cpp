// The training curriculum (the paper's Fig. 2): unimanual translation, rotation and full
// control; the bimanual basket handover; head-arm, torso-arm, base-arm and
// head-torso-base-arm coordination. The robot starts at the origin facing +x. Placements
// by reach are written as fit.pick(TIAGo's, G1's) (scene_fit.hpp, docs/host_sim.md).
#include <cmath>

#include "host_sim/scene_builders.hpp"

namespace teleop::host_sim {

namespace {
using namespace build;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;

/// Training table height [m]: 0.5 m below TIAGo's shoulders at lift 0.1, 0.235 m below G1's.
double table_m(const SceneFit& f) {
  return f.pick(0.55, 0.85);
}

/// A small room with the training table in front of the robot (its near edge 0.45 m ahead
/// for TIAGo, 0.33 m for G1, whose hands reach only 0.44 m ahead).
SceneLayout training_room(const SceneFit& f) {
  SceneLayout l;
  l.room = {{1.0, 0.0}, {2.0, 1.8}};
  l.furniture.push_back(table("table", f.pick(0.75, 0.63), 0.0, 0.3, 0.7, table_m(f)));
  l.torso_lift_m = 0.1;
  return l;
}

bool where_is(const SceneView& v, const char* name, const char* support) {
  const ObjectState* o = v.objects.find(name);
  return o != nullptr && o->where != Where::kHeld && o->support == support;
}

Scene unimanual_translation(const SceneFit& f) {
  Scene s;
  s.name = "unimanual_translation";
  s.group = "curriculum";
  s.description = "pick up a small container with the right arm and drop it into a jar";
  s.success_text = "the tube rests in the jar";
  s.layout = training_room(f);
  const double t = table_m(f);
  const Vec3 jar(f.pick(0.66, 0.40), f.pick(-0.14, -0.06), t);
  s.layout.objects.push_back(item("tube", f.pick(0.62, 0.37), f.pick(-0.38, -0.25), t, 0.02, 0.05));
  s.layout.objects.push_back(item("jar", jar.x(), jar.y(), t, 0.06, 0.05, ObjectKind::kBasket));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "tube", "jar"); };
  s.plan = [jar, t] {
    Plan p;
    pick(p, kR, "tube", 0.15);
    place(p, kR, "tube", Vec3(jar.x(), jar.y(), t + 0.10 + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene unimanual_rotation(const SceneFit& f) {
  Scene s;
  s.name = "unimanual_rotation";
  s.group = "curriculum";
  s.description = "flip a cup held in the right gripper and stack it onto another cup";
  s.success_text = "cup_a was turned past 90 degrees and rests on cup_b";
  s.layout = training_room(f);
  const double t = table_m(f);
  const Vec3 cup_b(f.pick(0.62, 0.38), f.pick(-0.40, -0.28), t);
  s.layout.objects.push_back(
      item("cup_a", f.pick(0.60, 0.38), f.pick(-0.16, -0.10), t, 0.035, 0.05));
  s.layout.objects.push_back(item("cup_b", cup_b.x(), cup_b.y(), t, 0.045, 0.05, ObjectKind::kMug));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) {
    const ObjectState* a = v.objects.find("cup_a");
    return where_is(v, "cup_a", "cup_b") && a->max_tilt_rad > M_PI / 2.0;
  };
  s.plan = [cup_b, t] {
    Plan p;
    pick(p, kR, "cup_a", 0.15);
    // Turn the cup over about the forward axis, the hand held where it is.
    p.push_back(
        phase(rotate_hand(kR, Vec3(1, 0, 0), -2.4, 0.8, hand_here(kR), [](const Observation& o) {
          return tilt_rad(*o.objects->find("cup_a")) > 1.6;
        })));
    place(p, kR, "cup_a", Vec3(cup_b.x(), cup_b.y(), t + 0.10 + 0.06), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene unimanual_full(const SceneFit& f) {
  Scene s;
  s.name = "unimanual_full";
  s.group = "curriculum";
  s.description = "take a rag from atop a jar and lay it on the marked spot of the table";
  s.success_text = "the rag lies in the marked spot";
  s.layout = training_room(f);
  const double t = table_m(f);
  const Vec2d mark{f.pick(0.60, 0.37), f.pick(-0.38, -0.26)};
  const Vec2d jar{f.pick(0.62, 0.39), f.pick(-0.14, -0.06)};
  s.layout.receptacles.push_back({"table_mark", {mark, {0.07, 0.07}}, t, t + 0.05});
  s.layout.objects.push_back(item("jar", jar.x, jar.y, t, 0.05, 0.06, ObjectKind::kBasket));
  s.layout.objects.push_back(item("rag", jar.x, jar.y, t + 0.12, 0.04, 0.01));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "rag", "table_mark"); };
  s.plan = [mark, t] {
    Plan p;
    pick(p, kR, "rag", 0.10);
    place(p, kR, "rag", Vec3(mark.x, mark.y, t + 0.03), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene bimanual_handover(const SceneFit& f) {
  Scene s;
  s.name = "bimanual_handover";
  s.group = "curriculum";
  s.description = "lift a large basket with both arms and hand it to the person in front";
  s.success_text = "the basket was released at hand-over height into the person's hands";
  s.layout = training_room(f);
  s.layout.torso_lift_m = 0.2;
  // The experimenter's hands: above the table's far half, from 0.84 m up (TIAGo; 0.29 m
  // above the table). G1's table is at 0.85 m, so its hand-over starts at 1.0 m, over the
  // table's near half where its hands reach.
  s.layout.receptacles.push_back({"experimenter",
                                  {{f.pick(0.78, 0.55), 0.0}, {f.pick(0.25, 0.22), 0.3}},
                                  f.pick(0.84, 1.0),
                                  f.pick(1.3, 1.4)});
  ObjectSpec basket =
      item("basket", f.pick(0.62, 0.39), 0.0, table_m(f), 0.14, 0.07, ObjectKind::kBasket);
  basket.handles_m = {{0.0, 0.16}, {0.0, -0.16}};
  basket.handle_z_m = 0.07;
  basket.hands_needed = 2;
  s.layout.objects.push_back(basket);
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "basket", "experimenter"); };
  const Vec3 lift = f.pick(Vec3(0.62, 0.16, 0.95), Vec3(0.38, 0.16, 1.13));
  const Vec3 give = f.pick(Vec3(0.68, 0.16, 0.96), Vec3(0.41, 0.16, 1.14));
  s.plan = [lift, give] {
    Plan p;
    p.push_back(phase(look_at(object_point("basket")), engage(kL), engage(kR)));
    p.push_back(phase(reach(kL, object_point("basket", Vec3(0, 0, 0.1), 0)),
                      reach(kR, object_point("basket", Vec3(0, 0, 0.1), 1))));
    p.push_back(phase(reach(kL, object_point("basket", Vec3::Zero(), 0), true),
                      reach(kR, object_point("basket", Vec3::Zero(), 1), true)));
    p.push_back(phase(grip(kL, true), grip(kR, true)));
    // Lift together to the hand-over height, then toward the person.
    const auto mirror = [](const Vec3& v) { return Vec3(v.x(), -v.y(), v.z()); };
    p.push_back(phase(reach(kL, point(lift)), reach(kR, point(mirror(lift)))));
    p.push_back(phase(reach(kL, point(give), true), reach(kR, point(mirror(give)), true)));
    p.push_back(phase(grip(kL, false), grip(kR, false)));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene head_arm(const SceneFit& f) {
  Scene s;
  s.name = "head_arm";
  s.group = "curriculum";
  s.description = "move a cup across the table with the left arm, keeping it in view";
  s.success_text = "the cup rests on the mark and the head looks at it";
  s.layout = training_room(f);
  // G1's head camera is fixed (pitched 0.83 rad down): its mark lies where it looks.
  const double t = table_m(f);
  const Vec2d mark{f.pick(0.62, 0.38), f.pick(0.08, 0.04)};
  s.layout.receptacles.push_back({"mark", {mark, {0.07, 0.07}}, t, t + 0.05});
  s.layout.objects.push_back(item("cup", f.pick(0.58, 0.37), f.pick(0.42, 0.26), t, 0.035, 0.05));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) {
    if (!where_is(v, "cup", "mark")) {
      return false;
    }
    // The head's gaze within ~20 degrees of the cup.
    const RobotPlant& p = v.plant;
    const Pose3 cam = p.torso_pose() * math::pose_from_origin<double>(p.spec().head.pan_origin);
    const Vec3 d =
        p.base_pose().rotation.transpose() * (v.objects.find("cup")->position - cam.translation);
    const double pan = std::atan2(d.y(), d.x());
    const double tilt = std::atan2(-d.z(), std::hypot(d.x(), d.y()));
    return std::abs(pan - p.head_pan_tilt()[0]) < 0.35 &&
           std::abs(tilt - p.head_pan_tilt()[1]) < 0.35;
  };
  s.plan = [mark, t] {
    Plan p;
    pick(p, kL, "cup", 0.12);
    place(p, kL, "cup", Vec3(mark.x, mark.y, t + 0.07), 0.08);
    p.push_back(phase(look_at(object_point("cup")), pause_arm(kL)));
    return p;
  };
  return s;
}

Scene torso_arm(const SceneFit& f) {
  Scene s;
  s.name = "torso_arm";
  s.group = "curriculum";
  s.description = "take a box from the lower shelf and put it on the upper one, raising the torso";
  s.success_text = "the box rests on the upper shelf level";
  s.layout = training_room(f);
  s.layout.furniture.clear();
  // G1 has no lift: its two levels are both within its fixed shoulders' reach, 0.2 m apart.
  const double upper = f.pick(0.95, 1.02);
  s.layout.furniture.push_back(
      shelf("shelf", f.pick(0.72, 0.55), 0.0, 0.2, 0.6, {f.pick(0.40, 0.82), upper}, 1.25));
  s.layout.torso_lift_m = 0.0;
  s.layout.objects.push_back(
      item("box", f.pick(0.60, 0.37), f.pick(-0.30, -0.20), f.pick(0.40, 0.82), 0.03, 0.05));
  s.max_seconds = 120.0;
  s.success = [](const SceneView& v) {
    const ObjectState* b = v.objects.find("box");
    return where_is(v, "box", "shelf") && b->support_level == 1;
  };
  const Vec3 out = f.pick(Vec3(0.56, -0.2, 0.62), Vec3(0.35, -0.2, 0.95));
  const Vec2d to{f.pick(0.60, 0.38), f.pick(-0.15, -0.12)};
  s.plan = [f, out, to, upper] {
    Plan p;
    pick(p, kR, "box", 0.08);
    // Raise the torso while the hand moves out of the lower shelf.
    p.push_back(with_torso(f, 0.35, reach(kR, point(out))));
    place(p, kR, "box", Vec3(to.x, to.y, upper + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene base_arm(const SceneFit& f) {
  Scene s;
  s.name = "base_arm";
  s.group = "curriculum";
  s.description = "find a cup on a side table and carry it through a narrow door to another table";
  s.success_text = "the cup rests on table_b, beyond the door";
  s.layout.room = {{1.8, 0.0}, {2.6, 1.8}};
  // G1: both tables nearer, their near edges 0.375 m beyond the stops, so that it drives
  // until the LiDAR guard holds its footprint 0.1 m off (about 0.39 m); they stand at 1.0 m,
  // where its hands reach 0.41 m ahead: the cup 2 cm inside the edge.
  const double t = f.pick(0.55, 1.0);
  s.layout.furniture.push_back(table("table_a", 0.0, f.pick(1.05, 0.875), 0.45, 0.3, t));
  s.layout.furniture.push_back({"door_north", {{2.2, 1.175}, {0.08, 0.625}}, 2.0, {}});
  s.layout.furniture.push_back({"door_south", {{2.2, -1.175}, {0.08, 0.625}}, 2.0, {}});
  s.layout.furniture.push_back(table("table_b", f.pick(3.85, 3.775), 0.0, 0.3, 0.5, t));
  s.layout.torso_lift_m = 0.1;
  s.layout.objects.push_back(item("cup", f.pick(0.25, 0.15), f.pick(0.86, 0.595), t, 0.035, 0.05));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) { return where_is(v, "cup", "table_b"); };
  const Vec3 tuck = f.pick(Vec3(0.45, -0.15, 0.75), Vec3(0.30, -0.18, 1.0));
  const Vec2d to{f.pick(3.70, 3.495), f.pick(-0.2, -0.15)};
  s.plan = [tuck, to, t] {
    Plan p;
    // Search: turn toward the side table while looking for the cup.
    p.push_back(phase(look_at(object_point("cup")), drive(0.0, 0.2, M_PI / 2.0)));
    pick(p, kR, "cup", 0.10);
    p.push_back(phase(reach(kR, in_base(tuck.x(), tuck.y(), tuck.z())), drive(0.9, 0.0, 0.0)));
    p.push_back(phase(look_at(point(Vec3(to.x, to.y, 0.6))), drive(3.1, 0.0, 0.0)));
    place(p, kR, "cup", Vec3(to.x, to.y, t + 0.07), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene head_torso_base_arm(const SceneFit& f) {
  Scene s;
  s.name = "head_torso_base_arm";
  s.group = "curriculum";
  s.description = "pick a box from a low table and place it on the high shelf across the room";
  s.success_text = "the box rests on the shelf's upper level";
  s.layout.room = {{0.8, 0.8}, {2.0, 1.8}};
  // G1 has no lift: its "low" table is 0.18 m below the shelf level, its lowest reach.
  const double low = f.pick(0.42, 0.82);
  s.layout.furniture.push_back(table("low_table", f.pick(0.75, 0.63), 0.0, 0.3, 0.4, low));
  s.layout.furniture.push_back(shelf("shelf", 0.5, 2.3, 0.5, 0.2, {0.5, 1.0}, 1.3));
  s.layout.torso_lift_m = 0.0;
  s.layout.objects.push_back(
      item("box", f.pick(0.60, 0.37), f.pick(-0.25, -0.20), low, 0.03, 0.05));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) {
    const ObjectState* b = v.objects.find("box");
    return where_is(v, "box", "shelf") && b->support_level == 1;
  };
  const Vec3 tuck = f.pick(Vec3(0.45, -0.2, 0.62), Vec3(0.30, -0.2, 1.0));
  // G1 first backs away from its table (0.03 m from its footprint), then drives to 0.375 m
  // from the shelf, until the LiDAR guard holds its footprint 0.1 m off (TIAGo stops at
  // 0.55 m), and places 0.41 m ahead.
  const Vec2d via{f.pick(0.0, -0.1), 0.9};
  const double stop_y = f.pick(1.55, 1.725);
  const Vec2d to{f.pick(0.70, 0.65), f.pick(2.17, 2.12)};
  s.plan = [f, tuck, via, stop_y, to] {
    Plan p;
    pick(p, kR, "box", 0.10);
    p.push_back(
        phase(reach(kR, in_base(tuck.x(), tuck.y(), tuck.z())), drive(via.x, via.y, M_PI / 2.0)));
    p.push_back(
        with_torso(f, 0.35, look_at(point(Vec3(0.7, 2.17, 1.0))), drive(0.5, stop_y, M_PI / 2.0)));
    place(p, kR, "box", Vec3(to.x, to.y, 1.0 + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

}  // namespace

void add_curriculum_scenes(const SceneFit& fit, std::vector<Scene>& out) {
  out.push_back(unimanual_translation(fit));
  out.push_back(unimanual_rotation(fit));
  out.push_back(unimanual_full(fit));
  out.push_back(bimanual_handover(fit));
  out.push_back(head_arm(fit));
  out.push_back(torso_arm(fit));
  out.push_back(base_arm(fit));
  out.push_back(head_torso_base_arm(fit));
}

}  // namespace teleop::host_sim
