#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/controller.hpp"
#include "host_sim/gui_warnings.hpp"
#include "host_sim/render.hpp"
#include "host_sim/render_png.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

namespace {
constexpr int kW = 960;
constexpr int kH = 540;

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void rounded(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
  cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
}

std::string short_num(double v) {
  return gui_number(v);
}

/// One arm's panel: ACTIVE / PAUSED, gripper, extension and its warning (above delta_arm_m).
void arm_panel(cairo_t* cr, double x, double y, const char* name, const io::ArmStatus<double>& a,
               double delta_arm_m) {
  rounded(cr, x, y, 220, 92, 10);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  text(cr, x + 12, y + 24, name, 15, true);
  rounded(cr, x + 110, y + 8, 98, 24, 6);
  if (a.homing) {
    cairo_set_source_rgb(cr, 0.2, 0.5, 0.95);
  } else if (a.engaged) {
    cairo_set_source_rgb(cr, 0.15, 0.7, 0.3);
  } else {
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  }
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  text(cr, x + 120, y + 25, a.homing ? "HOMING" : (a.engaged ? "ACTIVE" : "PAUSED"), 14, true);
  char line[64];
  std::snprintf(line, sizeof line, "gripper %s   reach %.2f m",
                a.gripper_closed ? "closed" : "open", a.extension_m);
  cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
  text(cr, x + 12, y + 52, line, 13);
  if (a.extension_warning) {
    cairo_set_source_rgb(cr, 1.0, 0.6, 0.1);
    text(cr, x + 12, y + 78, "ARM EXTENDED > " + short_num(delta_arm_m) + " m", 13, true);
  }
}

/// The torso height gauge: a vertical bar filled to the lift's fraction of its range.
void torso_gauge(cairo_t* cr, double x, double y, const io::Status<double>& s) {
  const double h = 220;
  rounded(cr, x - 10, y - 30, 80, h + 70, 10);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.55);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  text(cr, x, y - 10, "TORSO", 13, true);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, x + 15, y, 30, h);
  cairo_fill(cr);
  const double f = std::clamp(s.torso_fraction, 0.0, 1.0);
  cairo_set_source_rgb(cr, 0.25, 0.6, 0.95);
  cairo_rectangle(cr, x + 15, y + h * (1.0 - f), 30, h * f);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  char v[32];
  std::snprintf(v, sizeof v, "%.2f m", s.torso_lift_m);
  text(cr, x + 2, y + h + 25, v, 13);
}

/// The obstacle mini-map: the base in the middle, returns as dots, the red zone as a ring.
void minimap(cairo_t* cr, double cx, double cy, double radius_px, double footprint_m, double red_m,
             const io::MiniMap<double>& m) {
  const double range_m = 1.5;  // what the map shows around the base [m]
  const double k = radius_px / range_m;
  cairo_arc(cr, cx, cy, radius_px + 8, 0, 2 * M_PI);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
  cairo_fill(cr);
  // Red zone: within proximity_red_m of the footprint.
  cairo_arc(cr, cx, cy, (footprint_m + red_m) * k, 0, 2 * M_PI);
  cairo_set_source_rgba(cr, 0.9, 0.1, 0.1, m.proximity == io::Proximity::kRed ? 0.55 : 0.18);
  cairo_fill(cr);
  cairo_arc(cr, cx, cy, footprint_m * k, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 0.7, 0.7, 0.75);
  cairo_fill(cr);
  // Heading: robot +x points up on the map.
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, cx, cy);
  cairo_line_to(cr, cx, cy - footprint_m * k);
  cairo_set_line_width(cr, 2);
  cairo_stroke(cr);
  switch (m.proximity) {
    case io::Proximity::kRed:
      cairo_set_source_rgb(cr, 1.0, 0.2, 0.2);
      break;
    case io::Proximity::kCaution:
      cairo_set_source_rgb(cr, 1.0, 0.75, 0.2);
      break;
    case io::Proximity::kClear:
      cairo_set_source_rgb(cr, 0.3, 0.9, 0.4);
      break;
    case io::Proximity::kNoScan:
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
      break;
  }
  for (std::size_t i = 0; i < m.count && i < m.points_m.size(); ++i) {
    const double x = m.points_m[i][0];
    const double y = m.points_m[i][1];
    if (std::hypot(x, y) > range_m) {
      continue;
    }
    cairo_arc(cr, cx - y * k, cy - x * k, 3, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  char v[48];
  std::snprintf(v, sizeof v, "nearest %.2f m", m.min_distance_m);
  text(cr, cx - 45, cy + radius_px + 28, v, 13);
}

}  // namespace

PictureSize gui_size() {
  return {kW, kH};
}

std::string gui_png(const Simulation& sim) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kW, kH);
  cairo_t* cr = cairo_create(surface);
  draw_gui(cr, sim);
  cairo_destroy(cr);
  std::string png = png_bytes(surface);
  cairo_surface_destroy(surface);
  return png;
}

void draw_gui(cairo_t* cr, const Simulation& sim) {
  const io::Status<double>& s = sim.status();
  const control::ControlParams& params = sim.controller().params();
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, kW, kH);
  cairo_clip(cr);
  // Stand-in for the head camera's video: a dim room gradient.
  cairo_pattern_t* bg = cairo_pattern_create_linear(0, 0, 0, kH);
  cairo_pattern_add_color_stop_rgb(bg, 0, 0.32, 0.34, 0.38);
  cairo_pattern_add_color_stop_rgb(bg, 1, 0.16, 0.15, 0.14);
  cairo_set_source(cr, bg);
  cairo_paint(cr);
  cairo_pattern_destroy(bg);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.25);
  text(cr, kW / 2.0 - 95, kH / 2.0, "head camera view", 20);

  arm_panel(cr, 20, 20, "LEFT ARM", s.arms[0], params.delta_arm_m);
  arm_panel(cr, kW - 240, 20, "RIGHT ARM", s.arms[1], params.delta_arm_m);
  torso_gauge(cr, kW - 90, 170, s);
  minimap(cr, 130, kH - 150, 100, sim.plant().spec().base.footprint_radius_m,
          params.proximity_red_m, s.minimap);

  if (s.has_time_limit) {
    const int left = static_cast<int>(std::ceil(s.remaining_s));
    char t[32];
    std::snprintf(t, sizeof t, "%02d:%02d", left / 60, left % 60);
    rounded(cr, kW / 2.0 - 70, 14, 140, 50, 10);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
    cairo_fill(cr);
    if (s.remaining_s < 60.0) {
      cairo_set_source_rgb(cr, 1.0, 0.25, 0.2);
    } else {
      cairo_set_source_rgb(cr, 1, 1, 1);
    }
    text(cr, kW / 2.0 - 48, 52, t, 32, true);
  }

  const std::vector<GuiWarning> w = gui_warnings(s, params);
  double y = kH - 40.0 - 30.0 * static_cast<double>(w.size());
  for (const GuiWarning& warning : w) {
    const std::string& line = warning.text;
    rounded(cr, kW / 2.0 - 150, y - 21, 300, 28, 6);
    cairo_set_source_rgba(cr, 0.8, 0.35, 0.0, 0.85);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    text(cr, kW / 2.0 - 140, y, line, 15, true);
    y += 30.0;
  }
  char foot[96];
  std::snprintf(foot, sizeof foot, "tick %u   t = %.1f s", s.tick, sim.t_s());
  cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
  text(cr, kW - 200, kH - 14, foot, 12);
  cairo_restore(cr);
}

}  // namespace teleop::host_sim
