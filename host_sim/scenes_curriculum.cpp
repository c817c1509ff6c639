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

}  // namespace

void add_curriculum_scenes(std::vector<Scene>& out) {
  out.push_back(unimanual_translation());
}

}  // namespace teleop::host_sim
