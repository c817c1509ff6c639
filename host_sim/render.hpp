#pragma once
// The two pictures of a run, drawn with cairo: the home from above (walls, furniture,
// receptacles, objects, the base's path, the arms' reach) and the operator's status frame
// as the headset shows it (arm states, torso gauge, obstacle mini-map with its red zone,
// warnings, countdown). They are returned as PNG bytes, so that the caller writes the files
// with the same checks as every other output.

#include <string>

#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

/// topdown.png's bytes; empty when cairo could not draw or encode it.
std::string topdown_png(const Simulation& sim);

/// gui.png's bytes, from the last status frame; empty when cairo could not draw or encode it.
std::string gui_png(const Simulation& sim);

/// Frees cairo's and fontconfig's process-wide caches (fonts, patterns, the configuration).
/// Call once at exit, when no cairo object is alive; drawing afterwards is still allowed
/// (both libraries initialise again), only slower.
void release_render_caches();

}  // namespace teleop::host_sim
