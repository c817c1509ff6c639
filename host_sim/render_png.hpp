#pragma once
// The PNG encoding both pictures share: a cairo surface into bytes in memory.

#include <cairo.h>

#include <string>

namespace teleop::host_sim {

/// `surface` as PNG bytes; empty when the surface is in error or the encoding failed.
std::string png_bytes(cairo_surface_t* surface);

}  // namespace teleop::host_sim
