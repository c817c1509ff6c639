// The paper's four in-home care tasks.
#include "host_sim/scene_builders.hpp"

namespace teleop::host_sim {

void add_task_scenes(std::vector<Scene>& out) {
  (void)out;
}

}  // namespace teleop::host_sim
