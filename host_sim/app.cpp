#include "host_sim/app.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "host_sim/cli.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/render.hpp"
#include "host_sim/run_report.hpp"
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
}  // namespace

int run_app(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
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
  const std::string scene_name = o.scene.empty() ? default_scene_name() : o.scene;
  const Scene& scene = *find_scene(scene_name);

  std::unique_ptr<Operator> op;
  double seconds = o.seconds;
  if (is_csv_operator(o.op)) {
    CsvLoad load = load_operator_csv(o.op);
    if (!load.ok()) {
      err << "host_sim: " << load.error << "\n";
      return 2;
    }
    if (seconds <= 0.0) {
      seconds = load.rows.back().t_s + 1.0;
    }
    op = std::make_unique<CsvOperator>(std::move(load.rows));
  } else {
    const Strategy st = o.op == "coordinated" ? Strategy::kCoordinated : Strategy::kSequential;
    op = std::make_unique<ScriptedOperator>(scene.plan(), st, o.seed);
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    err << "host_sim: cannot create output directory '" << o.out_dir << "': " << ec.message()
        << "\n";
    return 1;
  }
  const std::string dir = o.out_dir + "/";
  TickLog log(dir + "log.csv");
  if (!log.ok()) {
    err << "host_sim: cannot write " << dir << "log.csv\n";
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
  ProgressBar bar(sim.duration_s());
  const auto* scripted = dynamic_cast<const ScriptedOperator*>(&sim.op());
  sim.run([&](double t) { bar.update(t, scripted != nullptr ? scripted->current() : "replay"); });
  bar.finish();

  const RunInfo info{scene.name, o.op, o.profile, o.seed};
  std::ofstream json(dir + "measures.json", std::ios::binary);
  json << measures_json(sim, info);
  if (!json) {
    err << "host_sim: cannot write " << dir << "measures.json\n";
    return 1;
  }
  if (!render_topdown(sim, dir + "topdown.png") || !render_gui(sim, dir + "gui.png")) {
    err << "host_sim: cannot write the pictures in " << dir << "\n";
    return 1;
  }
  out << summary_text(sim, info);
  out << "  outputs        " << dir << "{log.csv,measures.json,topdown.png,gui.png}\n";
  return 0;
}

}  // namespace teleop::host_sim
