// The training curriculum (the paper's Fig. 2): unimanual translation, rotation and full
// control; the bimanual basket handover; head-arm, torso-arm, base-arm and
// head-torso-base-arm coordination. The robot starts at the origin facing +x.
#include <cmath>

#include "host_sim/scene_builders.hpp"

namespace teleop::host_sim {

namespace {
using namespace build;
constexpr std::size_t kL = robots::kLeft;
constexpr std::size_t kR = robots::kRight;
constexpr double kTable_m = 0.55;  // training table height [m]

/// A small room with the training table in front of the robot.
SceneLayout training_room() {
  SceneLayout l;
  l.room = {{1.0, 0.0}, {2.0, 1.8}};
  l.furniture.push_back(table("table", 0.75, 0.0, 0.3, 0.7, kTable_m));
  l.torso_lift_m = 0.1;
  return l;
}

bool where_is(const SceneView& v, const char* name, const char* support) {
  const ObjectState* o = v.objects.find(name);
  return o != nullptr && o->where != Where::kHeld && o->support == support;
}

Scene unimanual_translation() {
  Scene s;
  s.name = "unimanual_translation";
  s.group = "curriculum";
  s.description = "pick up a small container with the right arm and drop it into a jar";
  s.success_text = "the tube rests in the jar";
  s.layout = training_room();
  s.layout.objects.push_back(item("tube", 0.62, -0.38, kTable_m, 0.02, 0.05));
  s.layout.objects.push_back(item("jar", 0.66, -0.14, kTable_m, 0.06, 0.05, ObjectKind::kBasket));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "tube", "jar"); };
  s.plan = [] {
    Plan p;
    pick(p, kR, "tube", 0.15);
    place(p, kR, "tube", Vec3(0.66, -0.14, kTable_m + 0.10 + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene unimanual_rotation() {
  Scene s;
  s.name = "unimanual_rotation";
  s.group = "curriculum";
  s.description = "flip a cup held in the right gripper and stack it onto another cup";
  s.success_text = "cup_a was turned past 90 degrees and rests on cup_b";
  s.layout = training_room();
  s.layout.objects.push_back(item("cup_a", 0.60, -0.16, kTable_m, 0.035, 0.05));
  s.layout.objects.push_back(item("cup_b", 0.62, -0.40, kTable_m, 0.045, 0.05, ObjectKind::kMug));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) {
    const ObjectState* a = v.objects.find("cup_a");
    return where_is(v, "cup_a", "cup_b") && a->max_tilt_rad > M_PI / 2.0;
  };
  s.plan = [] {
    Plan p;
    pick(p, kR, "cup_a", 0.15);
    // Turn the cup over about the forward axis, the hand held where it is.
    p.push_back(
        phase(rotate_hand(kR, Vec3(1, 0, 0), -2.4, 0.8, hand_here(kR), [](const Observation& o) {
          return tilt_rad(*o.objects->find("cup_a")) > 1.6;
        })));
    place(p, kR, "cup_a", Vec3(0.62, -0.40, kTable_m + 0.10 + 0.06), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene unimanual_full() {
  Scene s;
  s.name = "unimanual_full";
  s.group = "curriculum";
  s.description = "take a rag from atop a jar and lay it on the marked spot of the table";
  s.success_text = "the rag lies in the marked spot";
  s.layout = training_room();
  s.layout.receptacles.push_back(
      {"table_mark", {{0.60, -0.38}, {0.07, 0.07}}, kTable_m, kTable_m + 0.05});
  s.layout.objects.push_back(item("jar", 0.62, -0.14, kTable_m, 0.05, 0.06, ObjectKind::kBasket));
  s.layout.objects.push_back(item("rag", 0.62, -0.14, kTable_m + 0.12, 0.04, 0.01));
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "rag", "table_mark"); };
  s.plan = [] {
    Plan p;
    pick(p, kR, "rag", 0.10);
    place(p, kR, "rag", Vec3(0.60, -0.38, kTable_m + 0.03), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene bimanual_handover() {
  Scene s;
  s.name = "bimanual_handover";
  s.group = "curriculum";
  s.description = "lift a large basket with both arms and hand it to the person in front";
  s.success_text = "the basket was released at hand-over height into the person's hands";
  s.layout = training_room();
  s.layout.torso_lift_m = 0.2;
  // The experimenter's hands: above the table's far half, from 0.84 m up.
  s.layout.receptacles.push_back({"experimenter", {{0.78, 0.0}, {0.25, 0.3}}, 0.84, 1.3});
  ObjectSpec basket = item("basket", 0.62, 0.0, kTable_m, 0.14, 0.07, ObjectKind::kBasket);
  basket.handles_m = {{0.0, 0.16}, {0.0, -0.16}};
  basket.handle_z_m = 0.07;
  basket.hands_needed = 2;
  s.layout.objects.push_back(basket);
  s.max_seconds = 90.0;
  s.success = [](const SceneView& v) { return where_is(v, "basket", "experimenter"); };
  s.plan = [] {
    Plan p;
    p.push_back(phase(look_at(object_point("basket")), engage(kL), engage(kR)));
    p.push_back(phase(reach(kL, object_point("basket", Vec3(0, 0, 0.1), 0)),
                      reach(kR, object_point("basket", Vec3(0, 0, 0.1), 1))));
    p.push_back(phase(reach(kL, object_point("basket", Vec3::Zero(), 0), true),
                      reach(kR, object_point("basket", Vec3::Zero(), 1), true)));
    p.push_back(phase(grip(kL, true), grip(kR, true)));
    // Lift together to the hand-over height, then toward the person.
    p.push_back(
        phase(reach(kL, point(Vec3(0.62, 0.16, 0.95))), reach(kR, point(Vec3(0.62, -0.16, 0.95)))));
    p.push_back(phase(reach(kL, point(Vec3(0.68, 0.16, 0.96)), true),
                      reach(kR, point(Vec3(0.68, -0.16, 0.96)), true)));
    p.push_back(phase(grip(kL, false), grip(kR, false)));
    p.push_back(phase(pause_arm(kL), pause_arm(kR)));
    return p;
  };
  return s;
}

Scene head_arm() {
  Scene s;
  s.name = "head_arm";
  s.group = "curriculum";
  s.description = "move a cup across the table with the left arm, keeping it in view";
  s.success_text = "the cup rests on the mark and the head looks at it";
  s.layout = training_room();
  s.layout.receptacles.push_back({"mark", {{0.62, 0.08}, {0.07, 0.07}}, kTable_m, kTable_m + 0.05});
  s.layout.objects.push_back(item("cup", 0.58, 0.42, kTable_m, 0.035, 0.05));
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
  s.plan = [] {
    Plan p;
    pick(p, kL, "cup", 0.12);
    place(p, kL, "cup", Vec3(0.62, 0.08, kTable_m + 0.07), 0.08);
    p.push_back(phase(look_at(object_point("cup")), pause_arm(kL)));
    return p;
  };
  return s;
}

Scene torso_arm() {
  Scene s;
  s.name = "torso_arm";
  s.group = "curriculum";
  s.description = "take a box from the lower shelf and put it on the upper one, raising the torso";
  s.success_text = "the box rests on the upper shelf level";
  s.layout = training_room();
  s.layout.furniture.clear();
  s.layout.furniture.push_back(shelf("shelf", 0.72, 0.0, 0.2, 0.6, {0.40, 0.95}, 1.25));
  s.layout.torso_lift_m = 0.0;
  s.layout.objects.push_back(item("box", 0.60, -0.30, 0.40, 0.03, 0.05));
  s.max_seconds = 120.0;
  s.success = [](const SceneView& v) {
    const ObjectState* b = v.objects.find("box");
    return where_is(v, "box", "shelf") && b->support_level == 1;
  };
  s.plan = [] {
    Plan p;
    pick(p, kR, "box", 0.08);
    // Raise the torso while the hand moves out of the lower shelf.
    p.push_back(phase(torso(0.35), reach(kR, point(Vec3(0.56, -0.2, 0.62)))));
    place(p, kR, "box", Vec3(0.60, -0.15, 0.95 + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene base_arm() {
  Scene s;
  s.name = "base_arm";
  s.group = "curriculum";
  s.description = "find a cup on a side table and carry it through a narrow door to another table";
  s.success_text = "the cup rests on table_b, beyond the door";
  s.layout.room = {{1.8, 0.0}, {2.6, 1.8}};
  s.layout.furniture.push_back(table("table_a", 0.0, 1.05, 0.45, 0.3, kTable_m));
  s.layout.furniture.push_back({"door_north", {{2.2, 1.175}, {0.08, 0.625}}, 2.0, {}});
  s.layout.furniture.push_back({"door_south", {{2.2, -1.175}, {0.08, 0.625}}, 2.0, {}});
  s.layout.furniture.push_back(table("table_b", 3.85, 0.0, 0.3, 0.5, kTable_m));
  s.layout.torso_lift_m = 0.1;
  s.layout.objects.push_back(item("cup", 0.25, 0.86, kTable_m, 0.035, 0.05));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) { return where_is(v, "cup", "table_b"); };
  s.plan = [] {
    Plan p;
    // Search: turn toward the side table while looking for the cup.
    p.push_back(phase(look_at(object_point("cup")), drive(0.0, 0.2, M_PI / 2.0)));
    pick(p, kR, "cup", 0.10);
    p.push_back(phase(reach(kR, in_base(0.45, -0.15, 0.75)), drive(0.9, 0.0, 0.0)));
    p.push_back(phase(look_at(point(Vec3(3.7, -0.2, 0.6))), drive(3.1, 0.0, 0.0)));
    place(p, kR, "cup", Vec3(3.70, -0.2, kTable_m + 0.07), 0.08);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

Scene head_torso_base_arm() {
  Scene s;
  s.name = "head_torso_base_arm";
  s.group = "curriculum";
  s.description = "pick a box from a low table and place it on the high shelf across the room";
  s.success_text = "the box rests on the shelf's upper level";
  s.layout.room = {{0.8, 0.8}, {2.0, 1.8}};
  s.layout.furniture.push_back(table("low_table", 0.75, 0.0, 0.3, 0.4, 0.42));
  s.layout.furniture.push_back(shelf("shelf", 0.5, 2.3, 0.5, 0.2, {0.5, 1.0}, 1.3));
  s.layout.torso_lift_m = 0.0;
  s.layout.objects.push_back(item("box", 0.60, -0.25, 0.42, 0.03, 0.05));
  s.max_seconds = 150.0;
  s.success = [](const SceneView& v) {
    const ObjectState* b = v.objects.find("box");
    return where_is(v, "box", "shelf") && b->support_level == 1;
  };
  s.plan = [] {
    Plan p;
    pick(p, kR, "box", 0.10);
    p.push_back(phase(reach(kR, in_base(0.45, -0.2, 0.62)), drive(0.0, 0.9, M_PI / 2.0)));
    p.push_back(
        phase(torso(0.35), look_at(point(Vec3(0.7, 2.17, 1.0))), drive(0.5, 1.55, M_PI / 2.0)));
    place(p, kR, "box", Vec3(0.70, 2.17, 1.0 + 0.07), 0.06);
    p.push_back(phase(pause_arm(kR)));
    return p;
  };
  return s;
}

}  // namespace

void add_curriculum_scenes(std::vector<Scene>& out) {
  out.push_back(unimanual_translation());
  out.push_back(unimanual_rotation());
  out.push_back(unimanual_full());
  out.push_back(bimanual_handover());
  out.push_back(head_arm());
  out.push_back(torso_arm());
  out.push_back(base_arm());
  out.push_back(head_torso_base_arm());
}

}  // namespace teleop::host_sim
