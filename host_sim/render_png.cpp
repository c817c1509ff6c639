#include "host_sim/render_png.hpp"

#include <fontconfig/fontconfig.h>

#include "host_sim/render.hpp"

namespace teleop::host_sim {

namespace {
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

std::string png_bytes(cairo_surface_t* surface) {
  std::string out;
  if (cairo_surface_write_to_png_stream(surface, append, &out) != CAIRO_STATUS_SUCCESS) {
    out.clear();
  }
  return out;
}

void release_render_caches() {
  // cairo's toy text API keeps font faces that hold fontconfig patterns, and fontconfig keeps
  // its configuration: freed in this order (cairo first) they leave nothing for a leak check.
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace teleop::host_sim
