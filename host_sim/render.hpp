#pragma once
// The two pictures of a run, drawn with cairo: the home from above (walls, furniture,
// receptacles, objects, the base's path, the arms' reach) and the operator's status frame
// as the headset shows it (arm states, torso gauge, obstacle mini-map with its red zone,
// warnings, countdown).

#include <string>

#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

/// Writes topdown.png; false when the file cannot be written.
bool render_topdown(const Simulation& sim, const std::string& path);

/// Writes gui.png from the last status frame; false when the file cannot be written.
bool render_gui(const Simulation& sim, const std::string& path);

}  // namespace teleop::host_sim
