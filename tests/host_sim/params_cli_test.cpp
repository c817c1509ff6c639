// Parameters at run time through host_sim: the doc's table is the code's table, every
// profile's defaults validate, --param / --params / --list-params, one-line errors with
// exit code 2, and measures.json records what the run used.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "firmware/control/control_param_table.hpp"
#include "host_sim/app.hpp"
#include "host_sim/cli.hpp"
#include "host_sim/controller.hpp"
#include "tests/host_sim/app_run.hpp"

namespace teleop::host_sim {
namespace {

using app_testing::AppRun;
using app_testing::expect_bad;
using app_testing::run;

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string temp_dir(const std::string& name) {
  const std::string d =
      (std::filesystem::temp_directory_path() / ("teleop_params_" + name)).string();
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(ParamsDoc, ControlLoopDocTable_EqualsTheCodeTable) {
  const std::string doc = read_file(std::string(TELEOP_SOURCE_DIR) + "/docs/control-loop.md");
  const std::string begin = "<!-- params:begin -->\n";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find("<!-- params:end -->");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string in_doc = doc.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(in_doc, params_markdown())
      << "regenerate the table with: host_sim --list-params-markdown";
}

TEST(ParamsCli, EveryProfileDefault_Validates) {
  for (const std::string& p : profile_names()) {
    CliOptions o;
    o.profile = p;
    const ParamsLoad l = load_params(o);
    EXPECT_TRUE(l.ok()) << p << ": " << l.error;
  }
}

TEST(ParamsCli, ParamOverridesTheProfileDefault_InOrder) {
  CliOptions o;
  o.param_sets = {"delta_arm_m=0.6", "assist.base_yaw_at_head_pan_limit=true", "delta_arm_m = 0.65",
                  "clutch=hold"};
  const ParamsLoad l = load_params(o);
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_EQ(l.params.delta_arm_m, 0.65);  // the last assignment wins
  EXPECT_TRUE(l.params.assist.base_yaw_at_head_pan_limit);
  EXPECT_EQ(l.params.clutch, control::ClutchMode::kHold);
  EXPECT_EQ(l.params.delta_torso_m, 0.12);  // TIAGo's own default is kept
}

TEST(ParamsCli, CommandLineParamsApplyAfterTheFile) {
  const std::string d = temp_dir("file_order");
  std::ofstream(d + "/p.txt") << "# tuning\ndelta_arm_m = 0.55   # trailing comment\n\n"
                                 "damping_alpha = 0.3\r\n";
  CliOptions o;
  o.params_file = d + "/p.txt";
  o.param_sets = {"damping_alpha=0.4"};
  const ParamsLoad l = load_params(o);
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_EQ(l.params.delta_arm_m, 0.55);
  EXPECT_EQ(l.params.damping_alpha, 0.4);
}

TEST(ParamsCli, BadNamesAndValues_ExitTwoWithOneLineNamingTheParameter) {
  expect_bad({"--param", "no_such=1"}, "unknown parameter 'no_such'");
  expect_bad({"--param", "delta_arm_m=5"}, "'delta_arm_m' = 5 is out of range");
  expect_bad({"--param", "delta_arm_m=5"}, "[0.1, 2] m");
  expect_bad({"--param", "delta_arm_m=nan"}, "'delta_arm_m'");
  expect_bad({"--param", "delta_arm_m=inf"}, "'delta_arm_m'");
  expect_bad({"--param", "delta_arm_m=1e999"}, "'delta_arm_m'");
  expect_bad({"--param", "delta_arm_m=0.7m"}, "wants a number in [0.1, 2] m, got '0.7m'");
  expect_bad({"--param", "delta_arm_m="}, "'delta_arm_m'");
  expect_bad({"--param", "arm_ik_period_ticks=3"}, "power of two");
  expect_bad({"--param", "arm_ik_period_ticks=1.5"}, "an integer in [1, 8]");
  expect_bad({"--param", "clutch=sometimes"}, "wants toggle or hold");
  expect_bad({"--param", "assist.base_yaw_at_head_pan_limit=yes"}, "true or false");
  expect_bad({"--param", "analog_press_off=0.7"}, "'analog_press_off' (0.7) must be below");
  expect_bad({"--param", "delta_arm_m"}, "--param wants NAME=VALUE");
  expect_bad({"--param"}, "--param needs a value");
}

TEST(ParamsCli, BadParamsFile_NamesTheFileAndLine) {
  const std::string d = temp_dir("bad_file");
  std::ofstream(d + "/p.txt") << "delta_arm_m = 0.6\n# ok\nthis is not an assignment\n";
  expect_bad({"--params", d + "/p.txt"}, "p.txt:3: expected 'name = value'");
  std::ofstream(d + "/q.txt") << "\n\ndamping_alpha = 2\n";
  expect_bad({"--params", d + "/q.txt"}, "q.txt:3: parameter 'damping_alpha' = 2 is out of range");
  expect_bad({"--params", d + "/missing.txt"}, "cannot open the parameters file");
  expect_bad({"--params", d}, "not a regular file");
  std::ofstream(d + "/cr.txt") << "delta_arm_m = 0.6\rbogus\rclutch = hold\r";
  expect_bad({"--params", d + "/cr.txt"}, "cr.txt:2: expected 'name = value', got 'bogus'");
  expect_bad({"--param", "torso_repeat_interval_s=0.001"}, "shorter than one tick");
}

TEST(ParamsCli, ListParams_ShowsTheValuesTheRunWouldUse) {
  const AppRun r = run({"--list-params", "--param", "delta_arm_m=0.6", "--profile", "g1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("delta_arm_m"), std::string::npos);
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  bool saw = false;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.rfind("delta_arm_m ", 0) == 0) {
      saw = line.find(" 0.6 ") != std::string::npos;
    }
    if (line.rfind("delta_torso_m ", 0) == 0) {
      EXPECT_NE(line.find(" 0.5 "), std::string::npos) << "G1 keeps Table I's 0.5: " << line;
    }
  }
  EXPECT_TRUE(saw);
  EXPECT_EQ(rows, static_cast<int>(control::kControlParamTable.size()));
}

TEST(ParamsCli, MeasuresJson_RecordsTheParametersOfTheRun) {
  const std::string d = temp_dir("run");
  const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "2", "--out", d, "--param",
                        "delta_arm_m=0.6", "--param", "assist.base_yaw_at_head_pan_limit=true",
                        "--param", "clutch=hold"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string j = read_file(d + "/measures.json");
  EXPECT_NE(j.find("\"delta_arm_m\": 0.6,"), std::string::npos) << j;
  EXPECT_NE(j.find("\"assist.base_yaw_at_head_pan_limit\": true,"), std::string::npos);
  EXPECT_NE(j.find("\"clutch\": \"hold\","), std::string::npos);
  EXPECT_NE(j.find("\"delta_torso_m\": 0.12,"), std::string::npos);
}

}  // namespace
}  // namespace teleop::host_sim
