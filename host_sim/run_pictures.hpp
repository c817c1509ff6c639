#pragma once
// The pictures of a run besides topdown.png and gui.png: the GUI at each event that matters
// (events/NNN_<kind>.png, indexed in events/events.csv) and, with --video, run.mp4: the
// top-down view and the GUI side by side, one frame every 1/fps simulated seconds. Driven by
// the program after every simulation step; drawing is off the simulation itself.

#include <cairo.h>

#include <cstddef>
#include <string>

#include "host_sim/gui_events.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/video_writer.hpp"

namespace teleop::host_sim {

class RunPictures {
 public:
  /// `dir` ends with '/'. `fps` is used only with `video`.
  RunPictures(std::string dir, bool video, int fps);
  RunPictures(const RunPictures&) = delete;
  RunPictures& operator=(const RunPictures&) = delete;
  ~RunPictures();

  /// Creates events/ and opens the video. "" or why not.
  std::string start(const Simulation& sim);
  /// After each step: event pictures, and the video frames due by now.
  std::string after_step(const Simulation& sim);
  /// The last frame, the video's end, events.csv. "" or why not.
  std::string finish(const Simulation& sim);

  std::size_t events() const noexcept { return detector_.fired(); }
  std::int64_t video_frames() const noexcept { return video_.frames(); }
  const std::string& video_codec() const noexcept { return video_.codec(); }

 private:
  std::string frame(const Simulation& sim);

  std::string dir_;
  bool video_on_;
  int fps_;
  GuiEventDetector detector_;
  std::string index_ = "n,t_s,tick,kind,file\n";
  VideoWriter video_;
  cairo_surface_t* canvas_ = nullptr;
  int topdown_w_ = 0;
  std::int64_t next_frame_ = 0;
  double framed_t_s_ = -1.0;  // simulated time of the last frame [s]
};

}  // namespace teleop::host_sim
