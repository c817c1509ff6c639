#include "host_sim/scene.hpp"

namespace teleop::host_sim {

std::vector<std::string> scripted_operator_names() {
  return {"sequential", "coordinated"};
}

const std::vector<Scene>& all_scenes() {
  static const std::vector<Scene> scenes = [] {
    std::vector<Scene> s;
    add_curriculum_scenes(s);
    add_task_scenes(s);
    return s;
  }();
  return scenes;
}

const Scene* find_scene(const std::string& name) {
  for (const Scene& s : all_scenes()) {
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
