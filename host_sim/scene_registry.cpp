#include "host_sim/scene.hpp"

namespace teleop::host_sim {

std::vector<std::string> scripted_operator_names() {
  return {"sequential", "coordinated"};
}

namespace {
std::vector<Scene> build(const SceneFit& fit) {
  std::vector<Scene> s;
  add_curriculum_scenes(fit, s);
  add_task_scenes(fit, s);
  return s;
}
}  // namespace

const std::vector<Scene>& all_scenes(const std::string& profile) {
  static const std::vector<Scene> tiago = build(SceneFit::for_profile("tiago"));
  static const std::vector<Scene> g1 = build(SceneFit::for_profile("g1"));
  return SceneFit::for_profile(profile).g1() ? g1 : tiago;
}

const Scene* find_scene(const std::string& name, const std::string& profile) {
  for (const Scene& s : all_scenes(profile)) {
    if (s.name == name) {
      return &s;
    }
  }
  return nullptr;
}

const char* default_scene_name() {
  return "object_organization";
}

}  // namespace teleop::host_sim
