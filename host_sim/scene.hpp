#pragma once
// A scene: the home it is set in, its objects, its time limit, its success criterion and
// the scripted operators that complete it. The registry holds the training curriculum and
// the paper's four in-home tasks.

#include <functional>
#include <string>
#include <vector>

#include "host_sim/objects.hpp"
#include "host_sim/scene_fit.hpp"
#include "host_sim/scene_layout.hpp"
#include "host_sim/scripted_operator.hpp"

namespace teleop::host_sim {

/// What the success criterion may look at.
struct SceneView {
  const ObjectWorld& objects;
  const RobotPlant& plant;
  double t_s;
};

struct Scene {
  std::string name;
  std::string group;         ///< "curriculum" or "task"
  std::string description;   ///< one line: what has to be done
  std::string success_text;  ///< one line: what counts as done
  SceneLayout layout;
  double time_limit_s = 0.0;   ///< countdown in the status; 0 = none [s]
  double max_seconds = 240.0;  ///< default run length cap [s]
  std::function<bool(const SceneView&)> success;
  /// The scripted operator's plan; the strategy decides how its phases are executed.
  std::function<Plan()> plan;
};

/// Names of the scripted operators every scene offers.
std::vector<std::string> scripted_operator_names();

/// Every scene, curriculum first, in the paper's order, laid out for `profile` (G1 has its
/// own placements, scene_fit.hpp; every other profile TIAGo's).
const std::vector<Scene>& all_scenes(const std::string& profile = "tiago");
/// The scene named `name` laid out for `profile`, or nullptr.
const Scene* find_scene(const std::string& name, const std::string& profile = "tiago");
/// The scene `host_sim` runs with no arguments.
const char* default_scene_name();

// The two halves of the registry (scenes_curriculum.cpp, scenes_tasks.cpp).
void add_curriculum_scenes(const SceneFit& fit, std::vector<Scene>& out);
void add_task_scenes(const SceneFit& fit, std::vector<Scene>& out);

}  // namespace teleop::host_sim
