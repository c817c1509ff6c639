#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host_sim/render.hpp"
#include "host_sim/render_png.hpp"

namespace teleop::host_sim {

namespace {
/// World [m] to picture [px]: x right, y up (the picture's y is flipped).
struct View {
  double scale_px_per_m, x0_m, y1_m, margin_px;
  double px(double x) const { return margin_px + (x - x0_m) * scale_px_per_m; }
  double py(double y) const { return margin_px + (y1_m - y) * scale_px_per_m; }
};

void rect(cairo_t* cr, const View& v, const Rect& r) {
  cairo_rectangle(cr, v.px(r.center.x - r.half_extent.x), v.py(r.center.y + r.half_extent.y),
                  2.0 * r.half_extent.x * v.scale_px_per_m,
                  2.0 * r.half_extent.y * v.scale_px_per_m);
}

void label(cairo_t* cr, double x, double y, const std::string& text, double size) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

void object_colour(cairo_t* cr, Where w) {
  switch (w) {
    case Where::kHeld:
      cairo_set_source_rgb(cr, 0.95, 0.55, 0.1);
      break;
    case Where::kInBasket:
    case Where::kInReceptacle:
      cairo_set_source_rgb(cr, 0.2, 0.65, 0.3);
      break;
    case Where::kOnFloor:
    case Where::kKnocked:
      cairo_set_source_rgb(cr, 0.85, 0.15, 0.15);
      break;
    case Where::kResting:
      cairo_set_source_rgb(cr, 0.2, 0.4, 0.85);
      break;
  }
}
}  // namespace

namespace {
struct Frame {
  View view;
  double scale;
  double margin;
  PictureSize size;
};

Frame frame_of(const Simulation& sim) {
  const SceneLayout& l = sim.objects().layout();
  const double room_w = 2.0 * l.room.half_extent.x + 0.2;
  const double room_h = 2.0 * l.room.half_extent.y + 0.2;
  const double scale = std::min(900.0 / room_w, 700.0 / room_h);
  const double margin = 20.0;
  const int w = static_cast<int>(room_w * scale + 2 * margin);
  const int h = static_cast<int>(room_h * scale + 2 * margin + 50);
  return {View{scale, l.room.center.x - room_w / 2.0, l.room.center.y + room_h / 2.0, margin},
          scale, margin, PictureSize{w, h}};
}
}  // namespace

PictureSize topdown_size(const Simulation& sim) {
  return frame_of(sim).size;
}

std::string topdown_png(const Simulation& sim) {
  const PictureSize size = topdown_size(sim);
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size.width, size.height);
  cairo_t* cr = cairo_create(surface);
  draw_topdown(cr, sim);
  cairo_destroy(cr);
  std::string png = png_bytes(surface);
  cairo_surface_destroy(surface);
  return png;
}

void draw_topdown(cairo_t* cr, const Simulation& sim) {
  const SceneLayout& l = sim.objects().layout();
  const Frame frame = frame_of(sim);
  const View& v = frame.view;
  const double scale = frame.scale;
  const double margin = frame.margin;
  const int h = frame.size.height;
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, frame.size.width, frame.size.height);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Walls, then the floor inside them.
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  rect(cr, v, {l.room.center, {l.room.half_extent.x + 0.1, l.room.half_extent.y + 0.1}});
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.96, 0.94, 0.9);
  rect(cr, v, l.room);
  cairo_fill(cr);
  // 1 m grid.
  cairo_set_source_rgba(cr, 0, 0, 0, 0.08);
  cairo_set_line_width(cr, 1.0);
  for (double x = std::ceil(l.room.center.x - l.room.half_extent.x);
       x <= l.room.center.x + l.room.half_extent.x; x += 1.0) {
    cairo_move_to(cr, v.px(x), v.py(l.room.center.y - l.room.half_extent.y));
    cairo_line_to(cr, v.px(x), v.py(l.room.center.y + l.room.half_extent.y));
  }
  for (double y = std::ceil(l.room.center.y - l.room.half_extent.y);
       y <= l.room.center.y + l.room.half_extent.y; y += 1.0) {
    cairo_move_to(cr, v.px(l.room.center.x - l.room.half_extent.x), v.py(y));
    cairo_line_to(cr, v.px(l.room.center.x + l.room.half_extent.x), v.py(y));
  }
  cairo_stroke(cr);

  // Furniture, shaded by height, labelled with its name and surface heights.
  for (const Furniture& f : l.furniture) {
    const double k = std::clamp(1.0 - f.height_m / 1.6, 0.35, 0.85);
    cairo_set_source_rgb(cr, 0.55 * k + 0.2, 0.4 * k + 0.15, 0.25 * k + 0.1);
    rect(cr, v, f.footprint);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.2, 0.15, 0.1);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    std::string heights;
    for (const double lv : f.levels_m) {
      char b[16];
      std::snprintf(b, sizeof b, "%s%.2f", heights.empty() ? "" : "/", lv);
      heights += b;
    }
    cairo_set_source_rgb(cr, 1, 1, 1);
    label(cr, v.px(f.footprint.center.x - f.footprint.half_extent.x) + 3,
          v.py(f.footprint.center.y + f.footprint.half_extent.y) + 12,
          f.name + (heights.empty() ? "" : " " + heights + " m"), 10);
  }
  // Receptacles: dashed outlines.
  const double dash[] = {4.0, 3.0};
  for (const Receptacle& r : l.receptacles) {
    cairo_set_source_rgb(cr, 0.1, 0.55, 0.2);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    rect(cr, v, r.opening);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }

  // The base's path.
  const std::vector<Vec2d>& trail = sim.path();
  cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.7);
  cairo_set_line_width(cr, 2.0);
  for (std::size_t i = 0; i < trail.size(); ++i) {
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, v.px(trail[i].x), v.py(trail[i].y));
  }
  cairo_stroke(cr);

  // The robot now: footprint, heading, arm reach around each mount, grippers.
  const RobotPlant& p = sim.plant();
  const PlanarState b = p.world().base();
  const double fr = p.spec().base.footprint_radius_m;
  cairo_set_source_rgba(cr, 0.3, 0.3, 0.35, 0.85);
  cairo_arc(cr, v.px(b.x_m), v.py(b.y_m), fr * scale, 0, 2 * M_PI);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, v.px(b.x_m), v.py(b.y_m));
  cairo_line_to(cr, v.px(b.x_m + fr * std::cos(b.yaw_rad)), v.py(b.y_m + fr * std::sin(b.yaw_rad)));
  cairo_stroke(cr);
  for (std::size_t s = 0; s < 2; ++s) {
    const Vec3 mount =
        p.torso_pose() *
        math::pose_from_origin<double>(p.spec().arms[s].joints[0].origin).translation;
    cairo_set_source_rgba(cr, 0.5, 0.2, 0.6, 0.5);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.0);
    cairo_arc(cr, v.px(mount.x()), v.py(mount.y()), 0.7 * scale, 0, 2 * M_PI);  // delta_arm
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    const Vec3 g = p.gripper_pose(s).translation;
    cairo_set_source_rgb(cr, 0.5, 0.2, 0.6);
    cairo_move_to(cr, v.px(mount.x()), v.py(mount.y()));
    cairo_line_to(cr, v.px(g.x()), v.py(g.y()));
    cairo_stroke(cr);
    cairo_arc(cr, v.px(g.x()), v.py(g.y()), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }

  // Objects, coloured by where they are.
  for (const ObjectState& o : sim.objects().objects()) {
    object_colour(cr, o.where);
    cairo_arc(cr, v.px(o.position.x()), v.py(o.position.y()),
              std::max(3.0, o.spec.radius_m * scale), 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    label(cr, v.px(o.position.x()) + 5, v.py(o.position.y()) - 5, o.spec.name, 9);
  }

  // Caption.
  const TaskErrors e = sim.errors();
  char caption[256];
  std::snprintf(caption, sizeof caption,
                "%s: %s in %.1f s, %d errors  (1 m grid; dashed rings: "
                "0.7 m from each arm mount)",
                sim.scene().name.c_str(), sim.success() ? "done" : "NOT done", sim.task_time_s(),
                e.total());
  cairo_set_source_rgb(cr, 0, 0, 0);
  label(cr, margin, h - 20, caption, 13);
  cairo_restore(cr);
}

}  // namespace teleop::host_sim
