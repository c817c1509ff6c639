// The real chain in four processes on loopback: tools/send (UDP, the authenticated link) ->
// teleop_onboard --robot ros2|unitree (the core) -> Cyclone DDS -> host_sim --serve (the
// simulated robot on the robot's own topics, with no core inside). On the simulated clock the
// served robot answers each command with the state after it, so the run sees the states and
// commands of the in-process run; what may differ is what the middleware rounds (the laser's
// ranges travel as float32; a G1 state's joint angles as float32), so measures.json is
// compared field by field within a stated tolerance instead of byte for byte. The robot
// process killed mid-run: the robot side holds and stops the base, and a restarted robot is
// picked up without a jump.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "firmware/profiles/profiles.hpp"
#include "hal/linux/onboard/onboard_app.hpp"
#include "host_sim/app.hpp"
#include "host_sim/csv_operator.hpp"
#include "tests/onboard/child_process.hpp"
#include "tests/onboard/program_rig.hpp"

namespace teleop::onboard::testing {
namespace {

/// Every `"name": number` member of a measures.json, by dotted path ("errors.total").
std::map<std::string, double> numbers(const std::string& json) {
  std::map<std::string, double> out;
  std::istringstream in(json);
  std::string line;
  std::vector<std::string> path;
  while (std::getline(in, line)) {
    const std::size_t q1 = line.find('"');
    const std::size_t q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
    if (line.find('}') != std::string::npos && q1 == std::string::npos) {
      if (!path.empty()) {
        path.pop_back();
      }
      continue;
    }
    if (q2 == std::string::npos) {
      continue;
    }
    const std::string key = line.substr(q1 + 1, q2 - q1 - 1);
    const std::size_t colon = line.find(':', q2);
    if (colon == std::string::npos) {
      continue;
    }
    const std::string rest = line.substr(colon + 1);
    if (rest.find('{') != std::string::npos && rest.find('}') == std::string::npos) {
      path.push_back(key);
      continue;
    }
    std::string name;
    for (const std::string& p : path) {
      name.append(p).append(".");
    }
    name.append(key);
    char* end = nullptr;
    const double v = std::strtod(rest.c_str(), &end);
    if (end != rest.c_str()) {
      out[name] = v;
    }
  }
  return out;
}

struct Chain {
  std::string robot;    ///< ros2 | unitree
  std::string profile;  ///< tiago | g1
  std::string scene;
  double seconds;
  std::uint32_t domain;
};

/// The served run and the in-process run of the same recording.
struct ChainResult {
  std::string served_json;
  std::string reference_json;
  std::string onboard_json;
  std::string onboard_out;
  std::string served_out;
};

ChainResult run_chain(const Chain& c, const fs::path& dir) {
  ChainResult r;
  const std::string key = write_key(dir);
  const std::string csv = (dir / "rec.csv").string();
  std::ofstream(csv) << record(c.scene, c.seconds, c.profile);
  const host_sim::CsvLoad rows = host_sim::load_operator_csv(csv);
  EXPECT_TRUE(rows.ok());
  const std::string seconds = std::to_string(rows.rows.back().t_s + 1.0);

  std::ostringstream hs_out, hs_err;
  EXPECT_EQ(host_sim::run_app({"--scene", c.scene, "--profile", c.profile, "--operator", csv,
                               "--out", (dir / "reference").string()},
                              hs_out, hs_err),
            0)
      << hs_err.str();
  const std::string domain = std::to_string(c.domain);
  std::vector<std::string> served_args = {TELEOP_HOST_SIM_EXE,
                                          "--serve",
                                          c.robot,
                                          "--scene",
                                          c.scene,
                                          "--domain",
                                          domain,
                                          "--dds",
                                          "loopback",
                                          "--clock",
                                          "sim",
                                          "--seconds",
                                          seconds,
                                          "--idle-timeout",
                                          "20",
                                          "--out",
                                          (dir / "served").string()};
  if (c.robot == "ros2") {
    // The top-down view as the head camera, two pictures a simulated second.
    served_args.insert(served_args.end(), {"--camera", "2"});
  }
  ChildProcess served(served_args);
  EXPECT_TRUE(served.started());
  EXPECT_NE(served.read_line(30000).find("serving"), std::string::npos);
  ChildProcess onboard({TELEOP_ONBOARD_EXE,
                        "--key",
                        key,
                        "--robot",
                        c.robot,
                        "--profile",
                        c.profile,
                        "--domain",
                        domain,
                        "--dds",
                        "loopback",
                        "--listen",
                        "127.0.0.1:0",
                        "--clock",
                        "sim",
                        "--seconds",
                        seconds,
                        "--sim-timeout",
                        "5",
                        "--out",
                        (dir / "onboard").string()});
  EXPECT_TRUE(onboard.started());
  std::string line = onboard.read_line(30000);
  while (!line.empty() && port_of(line).empty()) {
    r.onboard_out.append(line);
    line = onboard.read_line(30000);
  }
  const std::string port = port_of(line);
  EXPECT_FALSE(port.empty()) << r.onboard_out << line;
  std::string send_out;
  EXPECT_EQ(run_send_in_process({"--key", key, "--to", "127.0.0.1:" + port, "--clock", "sim", csv},
                                send_out),
            0)
      << send_out;
  r.onboard_out.append(onboard.read_rest());
  EXPECT_EQ(onboard.wait(), 0) << r.onboard_out;
  r.served_out = served.read_rest();
  EXPECT_EQ(served.wait(), 0) << r.served_out;
  r.served_json = read_file(dir / "served" / "measures.json");
  r.reference_json = read_file(dir / "reference" / "measures.json");
  r.onboard_json = read_file(dir / "onboard" / "measures.json");
  return r;
}

/// The tolerance of the comparison: the task figures exactly (success, errors), times within
/// 3 ticks, every measure within 1 % or 3 ticks' worth, whichever is larger (the person-scale
/// activity figures a pause more, their episodes one more). Without
/// `hand_and_scan` (the G1 binding: its rubber hand reports a fixed opening and it has no
/// LiDAR scan, docs/robot-integration.md) the served robot cannot grasp and its core sees no
/// returns, so success, the task time and the near-obstacle measures are not compared.
void expect_agree(const std::string& reference, const std::string& served, double tick_s,
                  bool hand_and_scan = true) {
  const std::map<std::string, double> a = numbers(reference);
  const std::map<std::string, double> b = numbers(served);
  ASSERT_GT(a.size(), 20U) << reference;
  const bool done = reference.find("\"success\": true") != std::string::npos;
  if (hand_and_scan) {
    EXPECT_EQ(served.find("\"success\": true") != std::string::npos, done) << served;
  }
  for (const auto& [name, va] : a) {
    if (name.rfind("params.", 0) == 0 || name == "seed") {
      continue;
    }
    if (!hand_and_scan && (name == "task_time_s" || name.rfind("measures.near_obstacle", 0) == 0)) {
      continue;
    }
    ASSERT_EQ(b.count(name), 1U) << name;
    const double vb = b.at(name);
    if (name.rfind("errors.", 0) == 0) {
      EXPECT_EQ(va, vb) << name;
      continue;
    }
    // Activity is judged at a person's scale (pauses under 0.25 s filled, episodes joined
    // within it, docs/measures.md): a few ticks of the chain's timing can carry a pause
    // across that threshold, which moves these by up to one pause and one episode.
    if (name.size() > 9 && name.compare(name.size() - 9, 9, "_episodes") == 0) {
      EXPECT_NEAR(va, vb, 1.0) << name;
      continue;
    }
    const bool person_scale =
        name.find("_active_s") != std::string::npos ||
        name.find("coordinated") != std::string::npos ||
        name.find("discontinuation") != std::string::npos ||
        (name.find("_arm_s") != std::string::npos && name.find("limit") == std::string::npos) ||
        name == "measures.head_base_s" || name == "measures.bimanual_s";
    const double pause_s = person_scale ? 0.25 : 0.0;
    EXPECT_NEAR(va, vb, std::max(0.01 * std::fabs(va), 3.0 * tick_s) + pause_s + 1e-9) << name;
  }
}

TEST(OnboardDdsProgram, Ros2_FourProcesses_AgreeWithTheInProcessRun) {
  const fs::path dir = fresh_dir("dds_ros2");
  const ChainResult r = run_chain({"ros2", "tiago", "unimanual_translation", 8.0, 90}, dir);
  EXPECT_NE(r.reference_json.find("\"success\": true"), std::string::npos)
      << "the recording does the task";
  expect_agree(r.reference_json, r.served_json, 0.002);
  EXPECT_NE(r.onboard_json.find("\"losses\": 0"), std::string::npos) << r.onboard_json;
  // The served camera's pictures reached the robot side (best effort: most of the 16).
  const std::string camera = R"("camera": {"received": )";
  const std::size_t at = r.onboard_json.find(camera);
  ASSERT_NE(at, std::string::npos) << r.onboard_json;
  EXPECT_GE(std::stoi(r.onboard_json.substr(at + camera.size())), 8) << r.onboard_json;
  EXPECT_NE(r.onboard_json.find(R"("refused": 0}, "stale_odometry")", at), std::string::npos)
      << r.onboard_json;
}

// The G1's scripted operator does the scene in G1's own layout (docs/host_sim.md), in
// process; over the G1 binding the rubber hand does not grasp, so the served robot moves
// the same but does not finish the task.
TEST(OnboardDdsProgram, Unitree_FourProcesses_AgreeWithTheInProcessRun) {
  const fs::path dir = fresh_dir("dds_unitree");
  const ChainResult r = run_chain({"unitree", "g1", "unimanual_translation", 8.0, 91}, dir);
  EXPECT_NE(r.reference_json.find("\"success\": true"), std::string::npos)
      << "the recording does the task";
  EXPECT_NE(r.served_json.find("\"success\": false"), std::string::npos) << r.served_json;
  expect_agree(r.reference_json, r.served_json, 0.002, false);
  EXPECT_NE(r.onboard_json.find("\"losses\": 0"), std::string::npos) << r.onboard_json;
}

TEST(OnboardDdsProgram, SettingsAndOptions_ThatDoNotFit_StopWithOneLine) {
  const fs::path dir = fresh_dir("dds_settings");
  const std::string key = write_key(dir);
  const auto run = [&](std::vector<std::string> args) {
    std::vector<std::string> all{"--key",    key,  "--dds", "loopback",
                                 "--domain", "93", "--out", (dir / "out").string()};
    all.insert(all.end(), args.begin(), args.end());
    std::ostringstream out, err;
    const int code = run_onboard(all, out, err);
    return std::make_pair(code, err.str());
  };
  // A misspelt robot-side setting, another robot's setting, a bad value: named, exit 2,
  // before any DDS participant is made.
  auto r = run({"--robot", "ros2", "--param", "robot.state_timout_s=0.05"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("'robot.state_timout_s' is not a setting of --robot ros2"),
            std::string::npos)
      << r.second;
  r = run({"--robot", "unitree", "--param", "ros2.topic.joint_states=/js"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("not a setting of --robot unitree"), std::string::npos) << r.second;
  r = run({"--robot", "ros2", "--param", "robot.state_timeout_s=-1"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("robot.state_timeout_s wants seconds"), std::string::npos) << r.second;
  r = run({"--robot", "ros2", "--profile", "g1"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("--profile must be tiago"), std::string::npos) << r.second;
  r = run({"--robot", "sim", "--param", "ros2.topic.joint_states=/js"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("is a middleware setting"), std::string::npos) << r.second;
  // No robot on the domain: the start-up check gives up with one line (exit 2).
  r = run({"--robot", "ros2", "--param", "robot.start_wait_s=0.3"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("no state from the robot"), std::string::npos) << r.second;
}

TEST(OnboardDdsProgram, ServeOptions_ThatDoNotFit_StopWithOneLine) {
  const fs::path dir = fresh_dir("dds_serve_options");
  const auto run = [&](std::vector<std::string> args) {
    std::vector<std::string> all{"--dds", "loopback", "--domain",
                                 "94",    "--out",    (dir / "out").string()};
    all.insert(all.end(), args.begin(), args.end());
    std::ostringstream out, err;
    const int code = host_sim::run_app(all, out, err);
    return std::make_pair(code, err.str());
  };
  // LowState_ counts milliseconds: a lockstep at 1.5 kHz could not name its states.
  auto r = run({"--serve", "unitree", "--clock", "sim", "--param", "tick_rate_hz=1500"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("at least 1 ms on --serve unitree"), std::string::npos) << r.second;
  r = run({"--serve", "ros3"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("--serve wants ros2 or unitree"), std::string::npos) << r.second;
  r = run({"--serve", "ros2", "--param", "ros2.topic.bogus=/x"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("ros2.topic.bogus"), std::string::npos) << r.second;
  r = run({"--scene", "unimanual_translation", "--param", "ros2.topic.joint_states=/js"});
  EXPECT_EQ(r.first, 2);
  EXPECT_NE(r.second.find("only with --serve"), std::string::npos) << r.second;
}

/// The commanded arm joints of each row of a log.csv (columns left_q1..right_q7).
std::vector<std::vector<double>> arm_commands(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header: tick,t,head_pan,head_tilt,left_q1..
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream cells(line);
    std::string cell;
    int col = 0;
    while (std::getline(cells, cell, ',')) {
      if (col >= 4 && col < 18) {
        v.push_back(std::stod(cell));
      }
      ++col;
    }
    rows.push_back(v);
  }
  return rows;
}

class RobotRestart : public ::testing::TestWithParam<Chain> {};

TEST_P(RobotRestart, RobotKilledAndRestarted_HoldsThenResumesWithoutAJump) {
  const Chain& c = GetParam();
  const fs::path dir = fresh_dir("dds_restart_" + c.robot);
  const std::string key = write_key(dir);
  const std::string csv = (dir / "rec.csv").string();
  std::ofstream(csv) << record(c.scene, c.seconds, c.profile);
  const std::string domain = std::to_string(c.domain);
  const auto serve = [&](const std::string& out) {
    return std::make_unique<ChildProcess>(std::vector<std::string>{
        TELEOP_HOST_SIM_EXE, "--serve", c.robot, "--scene", c.scene, "--domain", domain, "--dds",
        "loopback", "--seconds", "60", "--out", (dir / out).string()});
  };
  auto first = serve("served_a");
  ASSERT_NE(first->read_line(30000).find("serving"), std::string::npos);
  ChildProcess onboard({TELEOP_ONBOARD_EXE, "--key", key, "--robot", c.robot, "--profile",
                        c.profile, "--domain", domain, "--dds", "loopback", "--listen",
                        "127.0.0.1:0", "--seconds", "7", "--out", (dir / "onboard").string()});
  std::string seen;
  std::string line = onboard.read_line(30000);
  while (!line.empty() && port_of(line).empty()) {
    seen.append(line);
    line = onboard.read_line(30000);
  }
  const std::string port = port_of(line);
  ASSERT_FALSE(port.empty()) << seen << line;
  std::string send_out;
  int send_code = -1;
  std::thread sender([&] {
    send_code = run_send_in_process({"--key", key, "--to", "127.0.0.1:" + port, csv}, send_out);
  });
  // The robot's process dies mid-run, once the operator has had time to move the arm (its
  // log passing 1 MB is about 4 s of its ticks, some 2.5 s into the recording): the robot
  // side must say it holds.
  const fs::path log_a = dir / "served_a" / "log.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(log_a, ec) || fs::file_size(log_a, ec) < 1000000U)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // polling the file, bounded
  }
  first->signal(SIGKILL);
  (void)first->wait();
  line = onboard.read_line(10000);
  EXPECT_NE(line.find("robot side lost"), std::string::npos) << line;
  // A new robot process, from its own start pose: the core must start again from there.
  auto second = serve("served_b");
  ASSERT_NE(second->read_line(30000).find("serving"), std::string::npos);
  line = onboard.read_line(10000);
  EXPECT_NE(line.find("robot side back"), std::string::npos) << line;
  sender.join();
  EXPECT_EQ(send_code, 0) << send_out;
  const std::string rest = onboard.read_rest();
  ASSERT_EQ(onboard.wait(), 0) << rest;
  second->signal(SIGINT);
  const std::string served_rest = second->read_rest();
  ASSERT_EQ(second->wait(), 0) << served_rest;

  const std::map<std::string, double> m = numbers(read_file(dir / "onboard" / "measures.json"));
  EXPECT_GE(m.at("robot_side.losses"), 1.0);
  EXPECT_GE(m.at("robot_side.resyncs"), 1.0);
  // What the restarted robot was commanded: from where it stood, never a step.
  const std::vector<std::vector<double>> rows =
      arm_commands(read_file(dir / "served_b" / "log.csv"));
  ASSERT_GT(rows.size(), 100U);
  // Each joint's speed cap (the description's limit times arm_velocity_scale) over three
  // ticks: at wall clock a served tick may apply up to two of the core's commands at once.
  // Returning to a command held from before the restart would be a step of its own.
  const robots::RobotSpec& spec =
      c.profile == "g1" ? profiles::G1Profile::kSpec : profiles::TiagoProfile::kSpec;
  const double scale = (c.profile == "g1" ? profiles::G1Profile::kDefaultParams
                                          : profiles::TiagoProfile::kDefaultParams)
                           .arm_velocity_scale;
  std::size_t steps = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      const double cap =
          spec.arms[j / io::kArmJoints].joints[j % io::kArmJoints].max_velocity_radps * scale;
      if (std::fabs(rows[i][j] - rows[i - 1][j]) > 3.0 * 0.002 * cap + 1e-9) {
        if (++steps <= 5) {
          ADD_FAILURE() << "row " << i << " joint " << j << ": " << rows[i - 1][j] << " -> "
                        << rows[i][j];
        }
      }
    }
  }
  EXPECT_EQ(steps, 0U);
}

INSTANTIATE_TEST_SUITE_P(Robots, RobotRestart,
                         ::testing::Values(Chain{"ros2", "tiago", "unimanual_translation", 5.0, 92},
                                           Chain{"unitree", "g1", "unimanual_translation", 5.0,
                                                 95}),
                         [](const auto& p) { return p.param.robot; });

}  // namespace
}  // namespace teleop::onboard::testing
