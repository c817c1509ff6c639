#include "host_sim/app.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>

#include "host_sim/cli.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/operator_population.hpp"
#include "host_sim/output_file.hpp"
#include "host_sim/render.hpp"
#include "host_sim/run_limits.hpp"
#include "host_sim/run_pictures.hpp"
#include "host_sim/run_report.hpp"
#include "host_sim/serve_run.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

namespace {
void list_all(std::ostream& out) {
  out << "scenes:\n";
  for (const Scene& s : all_scenes()) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-24s %-10s %s%s\n", s.name.c_str(), s.group.c_str(),
                  s.description.c_str(), s.name == default_scene_name() ? " (default)" : "");
    out << line;
  }
  out << "operators:\n";
  for (const std::string& o : scripted_operator_names()) {
    out << "  " << o << (o == "sequential" ? " (default)" : "") << "\n";
  }
  out << "  FILE.csv                 recorded input (docs/host_sim.md)\n";
  out << "profiles:\n";
  for (const std::string& p : profile_names()) {
    out << "  " << p << (p == "tiago" ? " (default)" : "") << "\n";
  }
}

/// A one-line progress bar on stderr, redrawn at most ten times a second of wall time.
class ProgressBar {
 public:
  explicit ProgressBar(double total_s) : total_s_(total_s), enabled_(isatty(STDERR_FILENO) != 0) {}
  void update(double t_s, const std::string& doing) {
    if (!enabled_) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) {
      return;
    }
    last_ = now;
    const int width = 30;
    const int filled = static_cast<int>(width * std::min(1.0, t_s / total_s_));
    std::fprintf(stderr, "\r[%-*.*s] %6.1f / %.0f s  %-28.28s", width, filled,
                 "##############################", t_s, total_s_, doing.c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) {
      std::fprintf(stderr, "\r%*s\r", 80, "");
    }
  }

 private:
  double total_s_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

/// The program; run_app() adds the check that `out` took everything.
int run_program(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const CliParse parsed = parse_cli(args);
  if (!parsed.ok()) {
    err << "host_sim: " << parsed.error << "\n";
    return 2;
  }
  const CliOptions& o = parsed.options;
  if (o.help) {
    out << usage();
    return 0;
  }
  if (o.list) {
    list_all(out);
    return 0;
  }
  if (o.list_params_markdown) {
    out << params_markdown();
    return 0;
  }
  const ParamsLoad params = load_params(o);
  if (!params.ok()) {
    err << "host_sim: " << params.error << "\n";
    return 2;
  }
  if (o.list_params) {
    out << list_params_text(params.params);
    return 0;
  }
  if (!o.serve.empty() && o.video) {
    err << "host_sim: --video records a headless run (with --serve the pictures are the "
           "robot's camera: --camera)\n";
    return 2;
  }
  if (!o.serve.empty()) {
    ServeOptions so;
    so.robot = o.serve;
    so.scene = o.scene;
    so.profile = o.serve == "unitree" ? "g1" : o.profile;
    so.params = params.params;
    so.bus.domain.domain_id = o.domain_id;
    if (!dds::apply_dds_mode(o.dds_mode, so.bus.domain)) {
      err << "host_sim: --dds needs a value\n";
      return 2;
    }
    so.bus.settings = params.middleware;
    so.out_dir = o.out_dir;
    so.seconds = o.seconds;
    so.seed = o.seed;
    so.lockstep = o.lockstep;
    so.idle_timeout_s = o.idle_timeout_s;
    so.camera_hz = o.camera_hz;
    return run_serve(so, out, err);
  }
  if (o.camera_hz > 0.0) {
    err << "host_sim: --camera publishes on the robot's middleware (only with --serve ros2)\n";
    return 2;
  }
  if (!params.middleware.empty()) {
    err << "host_sim: " << params.middleware.front().where << ": '"
        << params.middleware.front().name << "' is a middleware setting (only with --serve)\n";
    return 2;
  }
  const std::string scene_name = o.scene.empty() ? default_scene_name() : o.scene;
  const Scene& scene = *find_scene(scene_name, o.profile);

  std::unique_ptr<Operator> op;
  double seconds = o.seconds;
  if (is_csv_operator(o.op)) {
    CsvLoad load = load_operator_csv(o.op);
    if (!load.ok()) {
      err << "host_sim: " << load.error << "\n";
      return 2;
    }
    if (seconds <= 0.0) {
      // The parser holds t within kMaxRunSeconds; the extra second stays within it too.
      seconds = std::min(load.rows.back().t_s + 1.0, kMaxRunSeconds);
    }
    op = std::make_unique<CsvOperator>(std::move(load.rows));
  } else {
    const Strategy st = o.op == "coordinated" ? Strategy::kCoordinated : Strategy::kSequential;
    if (o.participant >= 0) {
      const auto n = static_cast<std::uint32_t>(o.participant);
      // The person's own random stream (pauses, distractions), apart from the scene's seed.
      op = std::make_unique<ScriptedOperator>(scene.plan(), st, o.seed ^ (n * 0x9E3779B9U),
                                              participant_style(n));
    } else {
      op = std::make_unique<ScriptedOperator>(scene.plan(), st, o.seed);
    }
  }

  const std::string made = create_output_dir(o.out_dir);
  if (!made.empty()) {
    err << "host_sim: " << made << "\n";
    return 1;
  }
  const std::string dir = o.out_dir + "/";
  TickLog log(dir + "log.csv");
  if (!log.ok()) {
    err << "host_sim: " << log.error() << "\n";
    return 1;
  }

  RunOptions ro;
  ro.seconds = seconds;
  ro.seed = o.seed;
  // A recording plays for its whole length (or --seconds): its last row is held, not "done".
  ro.end_on_success = !is_csv_operator(o.op);
  Simulation sim(scene, make_core_controller(o.profile, params.params, scene.time_limit_s),
                 std::move(op), ro);
  sim.set_log(&log);
  RunPictures pictures(dir, o.video, o.video_fps);
  std::string pictures_error = pictures.start(sim);
  if (!pictures_error.empty()) {
    err << "host_sim: " << pictures_error << "\n";
    return 1;
  }
  ProgressBar bar(sim.duration_s());
  const auto* scripted = dynamic_cast<const ScriptedOperator*>(&sim.op());
  // A log or a picture that cannot be written ends the run: the rest would be lost too.
  while (sim.step() && log.ok() && pictures_error.empty()) {
    pictures_error = pictures.after_step(sim);
    bar.update(sim.t_s(), scripted != nullptr ? scripted->current() : "replay");
  }
  bar.finish();
  if (!log.close()) {
    err << "host_sim: " << log.error() << "\n";
    return 1;
  }
  if (pictures_error.empty()) {
    pictures_error = pictures.finish(sim);
  }
  if (!pictures_error.empty()) {
    err << "host_sim: " << pictures_error << "\n";
    return 1;
  }

  RunInfo info{scene.name, o.op, o.profile, o.seed};
  if (o.participant >= 0) {
    info.participant = o.participant;
    info.participant_style = participant_style(static_cast<std::uint32_t>(o.participant));
  }
  const auto write_picture = [](const std::string& path, const std::string& png) {
    return png.empty() ? output_error(path, "cairo could not draw the picture")
                       : write_output_file(path, png);
  };
  std::string failed = write_output_file(dir + "measures.json", measures_json(sim, info));
  if (failed.empty()) {
    failed = write_picture(dir + "topdown.png", topdown_png(sim));
  }
  if (failed.empty()) {
    failed = write_picture(dir + "gui.png", gui_png(sim));
  }
  if (!failed.empty()) {
    err << "host_sim: " << failed << "\n";
    return 1;
  }
  out << summary_text(sim, info);
  out << "  outputs        " << dir << "{log.csv,measures.json,topdown.png,gui.png"
      << (o.video ? ",run.mp4" : "") << "}\n";
  out << "  events         " << pictures.events() << " GUI frames in " << dir << "events/";
  if (o.video) {
    out << "; run.mp4: " << pictures.video_frames() << " frames at " << o.video_fps << " fps ("
        << pictures.video_codec() << ")";
  }
  out << "\n";
  return 0;
}
}  // namespace

int run_app(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const int code = run_program(args, out, err);
  // What went to `out` (help, lists, the summary) is an output like the files: a full disk
  // or a closed pipe under it is an error, not a silent success.
  if (!out.flush() && code == 0) {
    err << "host_sim: cannot write the standard output\n";
    return 1;
  }
  return code;
}

}  // namespace teleop::host_sim
