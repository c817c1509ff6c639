#include "host_sim/run_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host_sim/controller.hpp"
#include "host_sim/output_file.hpp"
#include "host_sim/render.hpp"
#include "host_sim/render_png.hpp"

namespace teleop::host_sim {

RunPictures::RunPictures(std::string dir, bool video, int fps)
    : dir_(std::move(dir)), video_on_(video), fps_(fps) {}

RunPictures::~RunPictures() {
  if (canvas_ != nullptr) {
    cairo_surface_destroy(canvas_);
  }
}

std::string RunPictures::start(const Simulation& sim) {
  std::string err = create_output_dir(dir_ + "events");
  if (!err.empty() || !video_on_) {
    return err;
  }
  const PictureSize top = topdown_size(sim);
  const PictureSize gui = gui_size();
  topdown_w_ = top.width;
  // H.264 in 4:2:0 wants even sizes.
  const int w = (top.width + gui.width + 1) / 2 * 2;
  const int h = (std::max(top.height, gui.height) + 1) / 2 * 2;
  canvas_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  if (cairo_surface_status(canvas_) != CAIRO_STATUS_SUCCESS) {
    return output_error(dir_ + "run.mp4", "cairo could not make the frame");
  }
  return video_.open(dir_ + "run.mp4", w, h, fps_);
}

std::string RunPictures::frame(const Simulation& sim) {
  cairo_t* cr = cairo_create(canvas_);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_paint(cr);
  draw_topdown(cr, sim);
  cairo_translate(cr, topdown_w_, 0);
  draw_gui(cr, sim);
  cairo_destroy(cr);
  cairo_surface_flush(canvas_);
  return video_.write(cairo_image_surface_get_data(canvas_),
                      cairo_image_surface_get_stride(canvas_));
}

std::string RunPictures::after_step(const Simulation& sim) {
  const std::vector<std::string> kinds =
      detector_.step(sim.status(), sim.controller().params(), sim.t_s());
  const std::size_t first = detector_.fired() - kinds.size() + 1;  // numbered from 1
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    char name[96];
    std::snprintf(name, sizeof name, "%03zu_%s.png", first + i, kinds[i].c_str());
    const std::string png = gui_png(sim);
    const std::string path = dir_ + "events/" + name;
    std::string err = png.empty() ? output_error(path, "cairo could not draw the picture")
                                  : write_output_file(path, png);
    if (!err.empty()) {
      return err;
    }
    char row[192];
    std::snprintf(row, sizeof row, "%zu,%.3f,%u,%s,%s\n", first + i, sim.t_s(), sim.status().tick,
                  kinds[i].c_str(), name);
    index_ += row;
  }
  if (!video_.is_open()) {
    return {};
  }
  // Frame n shows the simulation at n / fps seconds (the first step at or after it; the
  // tolerance keeps t = n / fps, which ticks reach only to rounding, on its own frame).
  while (static_cast<double>(next_frame_) <= sim.t_s() * fps_ + 1e-6) {
    std::string err = frame(sim);
    if (!err.empty()) {
      return err;
    }
    ++next_frame_;
    framed_t_s_ = sim.t_s();
  }
  return {};
}

std::string RunPictures::finish(const Simulation& sim) {
  std::string err;
  if (video_.is_open()) {
    if (framed_t_s_ != sim.t_s()) {
      err = frame(sim);  // the end state, when the frame clock did not fall on it
    }
    const std::string closed = video_.close();
    if (err.empty()) {
      err = closed;
    }
  }
  if (detector_.dropped() > 0) {
    index_ += "# " + std::to_string(detector_.dropped()) + " more events not pictured\n";
  }
  const std::string written = write_output_file(dir_ + "events/events.csv", index_);
  return err.empty() ? written : err;
}

}  // namespace teleop::host_sim
