#pragma once
// What the program tests share: fresh directories, key files as tools/keygen writes them, a
// scripted operator recorded as an operator CSV, measures.json without what only one side
// writes, and the port teleop_onboard prints.

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hal/linux/send/send_app.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/scripted_operator.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::onboard::testing {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("onboard_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A key file as tools/keygen writes it: 64 hex digits, mode 0600.
inline std::string write_key(const fs::path& dir, mode_t mode = 0600, const std::string& hex = {}) {
  const fs::path p = dir / "link.key";
  std::ofstream(p) << (hex.empty() ? std::string("000102030405060708090a0b0c0d0e0f"
                                                 "101112131415161718191a1b1c1d1e1f")
                                   : hex)
                   << "\n";
  ::chmod(p.c_str(), mode);
  return p.string();
}

/// Records a scripted operator's samples in the operator CSV format, one row per new sample.
class Recorder final : public host_sim::Operator {
 public:
  explicit Recorder(std::unique_ptr<host_sim::Operator> inner) : inner_(std::move(inner)) {
    const std::vector<std::string> cols = host_sim::operator_csv_columns();
    for (std::size_t i = 0; i < cols.size(); ++i) {
      text_.append(i > 0 ? "," : "").append(cols[i]);
    }
    text_.append("\n");
  }
  void sample(const host_sim::Observation& obs, io::OperatorInput<double>& in) override {
    const std::uint32_t before = in.sequence;
    inner_->sample(obs, in);
    if (in.sequence != before) {
      row(obs.t_s, in);
    }
  }
  bool finished() const override { return inner_->finished(); }
  const std::string& text() const { return text_; }

 private:
  // A headset's values are binary32, and so is the wire: the recording holds them as such,
  // so that host_sim reading it and the robot receiving it see the same numbers.
  void num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, ",%.9g", static_cast<double>(static_cast<float>(v)));
    text_.append(b);
  }
  void row(double t, const io::OperatorInput<double>& in) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", t);
    text_.append(b);
    const auto& h = in.head.pose;
    for (double v : h.orientation_wxyz) num(v);
    for (double v : h.position_m) num(v);
    for (const auto& c : in.hands) {
      for (double v : c.pose.pose.position_m) num(v);
      for (double v : c.pose.pose.orientation_wxyz) num(v);
      num(c.grip);
      num(c.trigger);
      num(c.menu ? 1 : 0);
      num(c.pad[0]);
      num(c.pad[1]);
      num(c.pad_pressed ? 1 : 0);
    }
    text_.append("\n");
  }
  std::unique_ptr<host_sim::Operator> inner_;
  std::string text_;
};

/// The scene's scripted operator for `seconds` driving `profile`'s core, as a recording.
inline std::string record(const std::string& scene_name, double seconds,
                          const std::string& profile = "tiago") {
  const host_sim::Scene& scene = *host_sim::find_scene(scene_name, profile);
  auto rec = std::make_unique<Recorder>(std::make_unique<host_sim::ScriptedOperator>(
      scene.plan(), host_sim::Strategy::kSequential, 1));
  Recorder* view = rec.get();
  host_sim::RunOptions ro;
  ro.seconds = seconds;
  ro.end_on_success = false;
  host_sim::Simulation sim(scene, host_sim::make_core_controller(profile, scene.time_limit_s),
                           std::move(rec), ro);
  sim.run();
  return view->text();
}

/// measures.json without what only one side writes: the operator's name, and the onboard
/// program's "loop" and "link" objects.
inline std::string comparable(std::string json) {
  for (const char* key : {"  \"loop\": {", "  \"link\": {"}) {
    const std::size_t at = json.find(key);
    if (at != std::string::npos) {
      const std::size_t end = json.find("\n  }", at);
      // The member, its closing brace and the separator before it.
      const std::size_t sep = json.rfind(',', at);
      json.erase(sep, end + 4 - sep);
    }
  }
  std::istringstream in(json);
  std::string out, line;
  while (std::getline(in, line)) {
    if (line.find("\"operator\"") == std::string::npos &&
        line.find("\"op\"") == std::string::npos) {
      out.append(line).append("\n");
    }
  }
  return out;
}

/// The port teleop_onboard printed in its first line ("... listening on ADDR:PORT (...").
inline std::string port_of(const std::string& line) {
  const std::size_t colon = line.find("127.0.0.1:");
  if (colon == std::string::npos) {
    return {};
  }
  const std::size_t start = colon + 10;
  return line.substr(start, line.find(' ', start) - start);
}

inline int run_send_in_process(const std::vector<std::string>& args, std::string& out) {
  std::ostringstream o, e;
  const int code = send::run_send(args, o, e);
  out = o.str() + e.str();
  return code;
}

}  // namespace teleop::onboard::testing
