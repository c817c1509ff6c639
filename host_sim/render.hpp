#pragma once
// The two pictures of a run, drawn with cairo: the home from above (walls, furniture,
// receptacles, objects, the base's path, the arms' reach) and the operator's status frame
// as the headset shows it (arm states, torso gauge, obstacle mini-map with its red zone,
// warnings, countdown). They are returned as PNG bytes, so that the caller writes the files
// with the same checks as every other output.

#include <cairo.h>

#include <string>

#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

/// A picture's size [px].
struct PictureSize {
  int width = 0;
  int height = 0;
};

/// topdown.png's bytes; empty when cairo could not draw or encode it.
std::string topdown_png(const Simulation& sim);

/// gui.png's bytes, from the last status frame; empty when cairo could not draw or encode it.
std::string gui_png(const Simulation& sim);

/// The size of topdown.png for this run's scene, and of gui.png (fixed).
PictureSize topdown_size(const Simulation& sim);
PictureSize gui_size();

/// Draw the pictures onto `cr` with their top-left corner at its origin (the video puts
/// them side by side with a translation); each is clipped to its size.
void draw_topdown(cairo_t* cr, const Simulation& sim);
void draw_gui(cairo_t* cr, const Simulation& sim);

/// Frees cairo's and fontconfig's process-wide caches (fonts, patterns, the configuration).
/// Call once at exit, when no cairo object is alive; drawing afterwards is still allowed
/// (both libraries initialise again), only slower.
void release_render_caches();

}  // namespace teleop::host_sim
