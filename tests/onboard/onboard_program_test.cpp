// teleop_onboard and tools/send as programs, through their command lines: a recording played
// over the real link on the simulated clock gives the measures of the in-process host_sim run
// of the same recording; at real time the loop measures its jitter and latency; SIGINT stops
// the run cleanly; a bad key stops the program before it opens a socket.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "hal/linux/onboard/onboard_app.hpp"
#include "hal/linux/send/send_app.hpp"
#include "host_sim/app.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/scripted_operator.hpp"
#include "host_sim/simulation.hpp"
#include "tests/onboard/child_process.hpp"

namespace teleop::onboard::testing {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("onboard_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A key file as tools/keygen writes it: 64 hex digits, mode 0600.
std::string write_key(const fs::path& dir, mode_t mode = 0600, const std::string& hex = {}) {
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

/// The scene's scripted operator for `seconds`, as a recording.
std::string record(const std::string& scene_name, double seconds) {
  const host_sim::Scene& scene = *host_sim::find_scene(scene_name);
  auto rec = std::make_unique<Recorder>(std::make_unique<host_sim::ScriptedOperator>(
      scene.plan(), host_sim::Strategy::kSequential, 1));
  Recorder* view = rec.get();
  host_sim::RunOptions ro;
  ro.seconds = seconds;
  ro.end_on_success = false;
  host_sim::Simulation sim(scene, host_sim::make_core_controller("tiago", scene.time_limit_s),
                           std::move(rec), ro);
  sim.run();
  return view->text();
}

/// measures.json without what only one side writes: the operator's name, and the onboard
/// program's "loop" and "link" objects.
std::string comparable(std::string json) {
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
std::string port_of(const std::string& line) {
  const std::size_t colon = line.find("127.0.0.1:");
  if (colon == std::string::npos) {
    return {};
  }
  const std::size_t start = colon + 10;
  return line.substr(start, line.find(' ', start) - start);
}

int run_send_in_process(const std::vector<std::string>& args, std::string& out) {
  std::ostringstream o, e;
  const int code = send::run_send(args, o, e);
  out = o.str() + e.str();
  return code;
}

TEST(OnboardProgram, Lossless_SimClock_GivesTheMeasuresOfTheHostSimRun) {
  const fs::path dir = fresh_dir("lossless");
  const std::string key = write_key(dir);
  const std::string csv = (dir / "rec.csv").string();
  std::ofstream(csv) << record("unimanual_translation", 8.0);

  std::ostringstream hs_out, hs_err;
  ASSERT_EQ(host_sim::run_app({"--scene", "unimanual_translation", "--operator", csv, "--out",
                               (dir / "host_sim").string()},
                              hs_out, hs_err),
            0)
      << hs_err.str();
  const host_sim::CsvLoad rows = host_sim::load_operator_csv(csv);
  ASSERT_TRUE(rows.ok());
  const std::string seconds = std::to_string(rows.rows.back().t_s + 1.0);

  ChildProcess onboard({TELEOP_ONBOARD_EXE, "--key", key, "--scene", "unimanual_translation",
                        "--listen", "127.0.0.1:0", "--clock", "sim", "--seconds", seconds,
                        "--sim-timeout", "3", "--out", (dir / "onboard").string()});
  ASSERT_TRUE(onboard.started());
  const std::string first = onboard.read_line(30000);
  const std::string port = port_of(first);
  ASSERT_FALSE(port.empty()) << first;
  std::string send_out;
  EXPECT_EQ(run_send_in_process({"--key", key, "--to", "127.0.0.1:" + port, "--clock", "sim", csv},
                                send_out),
            0)
      << send_out;
  const std::string rest = onboard.read_rest();
  ASSERT_EQ(onboard.wait(), 0) << rest;
  EXPECT_NE(rest.find("ended by time cap"), std::string::npos) << rest;

  const std::string a = comparable(read_file(dir / "host_sim" / "measures.json"));
  const std::string b = comparable(read_file(dir / "onboard" / "measures.json"));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\"success\": true"), std::string::npos) << "the recording does the task";
}

TEST(OnboardProgram, RealTime_TenSeconds_MeasuresJitterAndLatency) {
  const fs::path dir = fresh_dir("realtime");
  const std::string key = write_key(dir);
  const std::string csv = (dir / "rec.csv").string();
  std::ofstream(csv) << record("unimanual_translation", 9.5);

  ChildProcess onboard({TELEOP_ONBOARD_EXE, "--key", key, "--scene", "unimanual_translation",
                        "--listen", "127.0.0.1:0", "--seconds", "11", "--out",
                        (dir / "onboard").string()});
  ASSERT_TRUE(onboard.started());
  const std::string port = port_of(onboard.read_line(30000));
  ASSERT_FALSE(port.empty());
  std::string send_out;
  EXPECT_EQ(run_send_in_process({"--key", key, "--to", "127.0.0.1:" + port, csv}, send_out), 0)
      << send_out;
  const std::string rest = onboard.read_rest();
  ASSERT_EQ(onboard.wait(), 0) << rest;
  EXPECT_NE(rest.find("tick jitter"), std::string::npos) << rest;
  EXPECT_NE(rest.find("rx->command"), std::string::npos) << rest;

  const std::string json = read_file(dir / "onboard" / "measures.json");
  const std::size_t loop = json.find("\"loop\"");
  ASSERT_NE(loop, std::string::npos) << json;
  // 11 s of simulated time at 500 Hz, however late the ticks ran.
  EXPECT_NE(json.find("\"ticks\": 5500", loop), std::string::npos) << json.substr(loop, 400);
  const auto value = [&](const std::string& k) {
    const std::size_t at = json.find("\"" + k + "\": ", loop);
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + k.size() + 4));
  };
  EXPECT_GT(value("latency_p50_us"), 0.0);
  EXPECT_LE(value("latency_p50_us"), value("latency_p99_us"));
  EXPECT_LE(value("latency_p99_us"), value("latency_max_us"));
  EXPECT_LE(value("jitter_p50_us"), value("jitter_p99_us"));
  EXPECT_LE(value("jitter_p99_us"), value("jitter_max_us"));
  EXPECT_GE(value("jitter_p50_us"), 0.0);
}

TEST(OnboardProgram, Sigint_StopsAndWritesTheOutputs) {
  const fs::path dir = fresh_dir("sigint");
  const std::string key = write_key(dir);
  ChildProcess onboard({TELEOP_ONBOARD_EXE, "--key", key, "--listen", "127.0.0.1:0", "--seconds",
                        "600", "--out", (dir / "onboard").string()});
  ASSERT_TRUE(onboard.started());
  ASSERT_FALSE(port_of(onboard.read_line(30000)).empty());
  onboard.signal(SIGINT);
  const std::string rest = onboard.read_rest();
  EXPECT_EQ(onboard.wait(), 0) << rest;
  EXPECT_NE(rest.find("ended by signal"), std::string::npos) << rest;
  EXPECT_TRUE(fs::exists(dir / "onboard" / "measures.json"));
  EXPECT_TRUE(fs::exists(dir / "onboard" / "log.csv"));
}

TEST(OnboardProgram, BadKeys_StopBeforeTheSocketOpens) {
  const fs::path dir = fresh_dir("keys");
  const std::string open_key = write_key(dir, 0644);
  std::ostringstream out, err;
  EXPECT_EQ(run_onboard({"--key", open_key, "--listen", "127.0.0.1:0"}, out, err), 2);
  EXPECT_NE(err.str().find("link.key"), std::string::npos) << err.str();
  std::ostringstream out2, err2;
  EXPECT_EQ(run_onboard({"--key", (dir / "missing.key").string()}, out2, err2), 2);
  EXPECT_NE(err2.str().find("missing.key"), std::string::npos) << err2.str();
  const std::string short_key = write_key(dir, 0600, "00112233");
  std::ostringstream out3, err3;
  EXPECT_EQ(run_onboard({"--key", short_key}, out3, err3), 2);
  const std::string e3 = err3.str();
  EXPECT_EQ(std::count(e3.begin(), e3.end(), '\n'), 1) << e3;
}

TEST(OnboardProgram, Send_WithoutARobot_FailsWithOneLine) {
  const fs::path dir = fresh_dir("norobot");
  const std::string key = write_key(dir);
  const std::string csv = (dir / "rec.csv").string();
  std::ofstream(csv) << record("unimanual_translation", 0.2);
  // A port nothing listens on: the hello packets get no answer.
  std::string out;
  EXPECT_EQ(run_send_in_process({"--key", key, "--to", "127.0.0.1:9", csv}, out), 1);
  EXPECT_NE(out.find("no authenticated answer"), std::string::npos) << out;
}

}  // namespace
}  // namespace teleop::onboard::testing
