// The command line: every bad-argument path is a one-line error and exit code 2; --help and
// --list work; a run writes its four outputs.
#include "host_sim/cli.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "host_sim/app.hpp"
#include "host_sim/csv_operator.hpp"
#include "host_sim/run_limits.hpp"
#include "host_sim/scene.hpp"
#include "tests/host_sim/app_run.hpp"

namespace teleop::host_sim {
namespace {

using app_testing::AppRun;
using app_testing::expect_bad;
using app_testing::run;

TEST(Cli, DefaultsParse_WhenNoArguments) {
  const CliParse p = parse_cli({});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.options.op, "sequential");
  EXPECT_EQ(p.options.profile, "tiago");
  EXPECT_EQ(p.options.out_dir, "host_sim_out");
  EXPECT_EQ(p.options.seed, 1U);
}

TEST(Cli, EveryFlagParses_WhenValid) {
  const CliParse p = parse_cli({"--scene", "hydration", "--operator", "coordinated", "--seconds",
                                "12.5", "--seed", "42", "--out", "x", "--profile", "g1"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.options.scene, "hydration");
  EXPECT_EQ(p.options.op, "coordinated");
  EXPECT_DOUBLE_EQ(p.options.seconds, 12.5);
  EXPECT_EQ(p.options.seed, 42U);
  EXPECT_EQ(p.options.out_dir, "x");
  EXPECT_EQ(p.options.profile, "g1");
}

TEST(Cli, Camera_IsARateInRange_OnlyForServe) {
  const CliParse p = parse_cli({"--serve", "ros2", "--camera", "2.5"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_DOUBLE_EQ(p.options.camera_hz, 2.5);
  EXPECT_DOUBLE_EQ(parse_cli({}).options.camera_hz, 0.0);
  expect_bad({"--serve", "ros2", "--camera", "31"}, "--camera");
  expect_bad({"--serve", "ros2", "--camera", "-1"}, "--camera");
  expect_bad({"--serve", "ros2", "--camera", "nan"}, "--camera");
  expect_bad({"--camera", "2"}, "only with --serve ros2");
}

TEST(Cli, Video_IsAFlagWithAFrameRateInRange) {
  EXPECT_FALSE(parse_cli({}).options.video);
  EXPECT_EQ(parse_cli({}).options.video_fps, 25);
  const CliParse p = parse_cli({"--video", "--video-fps", "60"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_TRUE(p.options.video);
  EXPECT_EQ(p.options.video_fps, 60);
  expect_bad({"--video-fps", "0"}, "--video-fps");
  expect_bad({"--video-fps", "61"}, "--video-fps");
  expect_bad({"--video-fps", "2.5"}, "--video-fps");
}

TEST(Cli, Exit2_WhenUnknownFlag) {
  expect_bad({"--frobnicate"}, "unknown argument");
}
TEST(Cli, Exit2_WhenValueMissing) {
  expect_bad({"--scene"}, "needs a value");
}
TEST(Cli, Exit2_WhenValueEmpty) {
  expect_bad({"--out", ""}, "needs a value");
}
TEST(Cli, Exit2_WhenUnknownScene) {
  expect_bad({"--scene", "kitchen"}, "unknown scene");
}
TEST(Cli, Exit2_WhenUnknownOperator) {
  expect_bad({"--operator", "lazy"}, "unknown operator");
}
TEST(Cli, Exit2_WhenUnknownProfile) {
  expect_bad({"--profile", "pr2"}, "unknown profile");
}
TEST(Cli, Exit2_WhenSecondsNotANumber) {
  expect_bad({"--seconds", "ten"}, "--seconds");
}
TEST(Cli, Exit2_WhenSecondsNegative) {
  expect_bad({"--seconds", "-3"}, "--seconds");
}
TEST(Cli, Exit2_WhenSecondsZero) {
  expect_bad({"--seconds", "0"}, "--seconds");
}
TEST(Cli, Exit2_WhenSecondsNaN) {
  expect_bad({"--seconds", "nan"}, "--seconds");
}
TEST(Cli, Exit2_WhenSecondsTrailingJunk) {
  expect_bad({"--seconds", "5s"}, "--seconds");
}
TEST(Cli, Exit2_WhenSeedNegative) {
  expect_bad({"--seed", "-1"}, "--seed");
}
TEST(Cli, Exit2_WhenSeedFractional) {
  expect_bad({"--seed", "1.5"}, "--seed");
}
TEST(Cli, Exit2_WhenSeedTooLarge) {
  expect_bad({"--seed", "4294967296"}, "--seed");
}

TEST(Cli, Exit2_WhenOperatorFileMissing) {
  expect_bad({"--operator", "/nonexistent/rec.csv"}, "cannot open");
}

TEST(Cli, Exit2WithLineNumber_WhenOperatorFileMalformed) {
  const std::string path = testing::TempDir() + "bad_operator.csv";
  {
    std::ofstream f(path);
    const std::vector<std::string> cols = operator_csv_columns();
    for (std::size_t i = 0; i < cols.size(); ++i) {
      f << (i ? "," : "") << cols[i];
    }
    f << "\n0";
    for (std::size_t i = 1; i < cols.size(); ++i) {
      f << ",0";
    }
    f << "\n0.5,oops\n";
  }
  expect_bad({"--operator", path}, "bad_operator.csv:3:");
}

TEST(Cli, RecordedOperatorDrivesTheBase_WhenCsvPlaysLeftPadForward) {
  // GIVEN a recording: still for 0.5 s, then the left pad clicked forward for 1 s
  const std::string path = testing::TempDir() + "forward.csv";
  {
    std::ofstream f(path);
    const std::vector<std::string> cols = operator_csv_columns();
    for (std::size_t i = 0; i < cols.size(); ++i) {
      f << (i ? "," : "") << cols[i];
    }
    f << "\n";
    for (const double t : {0.0, 0.5, 1.5}) {
      const bool pushing = t == 0.5;
      for (std::size_t i = 0; i < cols.size(); ++i) {
        const std::string& c = cols[i];
        double v = 0.0;
        if (c == "t") v = t;
        if (c == "head_qw" || c == "left_qw" || c == "right_qw") v = 1.0;
        if (c == "head_py") v = 1.6;
        if (c == "left_py" || c == "right_py") v = 1.1;
        if (c == "left_px") v = -0.2;
        if (c == "right_px") v = 0.2;
        if (pushing && (c == "left_pad_y" || c == "left_pad_press")) v = 1.0;
        f << (i ? "," : "") << v;
      }
      f << "\n";
    }
  }
  const std::string dir = testing::TempDir() + "host_sim_csv_run";
  std::filesystem::remove_all(dir);
  // WHEN host_sim plays it for 3 s
  const AppRun r = run({"--scene", "base_arm", "--operator", path, "--seconds", "3", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  // THEN the base moved forward (x) and the link never counted as lost
  std::ifstream log(dir + "/log.csv");
  std::string line, last;
  std::getline(log, line);
  const std::string header = line;
  int rows = 0;
  bool lost = false;
  std::size_t lost_col = 0, x_col = 0, col = 0;
  for (std::size_t p = 0, q; p <= header.size(); p = q + 1, ++col) {
    q = header.find(',', p);
    q = q == std::string::npos ? header.size() : q;
    const std::string name = header.substr(p, q - p);
    lost_col = name == "input_lost" ? col : lost_col;
    x_col = name == "base_x" ? col : x_col;
  }
  auto field = [](const std::string& row, std::size_t k) {
    std::size_t p = 0;
    for (std::size_t i = 0; i < k; ++i) {
      p = row.find(',', p) + 1;
    }
    return std::stod(row.substr(p, row.find(',', p) - p));
  };
  while (std::getline(log, line)) {
    ++rows;
    lost = lost || field(line, lost_col) != 0.0;
    last = line;
  }
  EXPECT_EQ(rows, 1500);  // 3 s at 500 Hz
  EXPECT_FALSE(lost);
  EXPECT_GT(field(last, x_col), 0.1);
}

TEST(Cli, HelpPrintsUsage_WhenAsked) {
  const AppRun r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("usage: host_sim"), std::string::npos);
  // The help keeps in step with the limits and the formats it names.
  char cap[32];
  std::snprintf(cap, sizeof cap, "%.0f s", kMaxRunSeconds);
  EXPECT_NE(r.out.find(cap), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dropout=1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 when an output"), std::string::npos) << r.out;
}

TEST(Cli, ListNamesEverySceneAndOperator_WhenAsked) {
  const AppRun r = run({"--list"});
  EXPECT_EQ(r.code, 0);
  for (const Scene& s : all_scenes()) {
    EXPECT_NE(r.out.find(s.name), std::string::npos) << s.name;
  }
  EXPECT_NE(r.out.find("coordinated"), std::string::npos);
  EXPECT_NE(r.out.find("FILE.csv"), std::string::npos);
}

TEST(Cli, WritesFourOutputs_WhenRunToCompletion) {
  const std::string dir = testing::TempDir() + "host_sim_cli_run";
  std::filesystem::remove_all(dir);
  const AppRun r = run({"--scene", "unimanual_translation", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("success        yes"), std::string::npos) << r.out;
  for (const char* f : {"log.csv", "measures.json", "topdown.png", "gui.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
    EXPECT_GT(std::filesystem::file_size(dir + "/" + f), 100U) << f;
  }
  std::ifstream json(dir + "/measures.json");
  std::ostringstream js;
  js << json.rdbuf();
  const std::string j = js.str();
  EXPECT_NE(j.find("\"success\": true"), std::string::npos);
  EXPECT_NE(j.find("\"coordinated_s\""), std::string::npos);
  EXPECT_NE(j.find("\"failed_grasps\": 0"), std::string::npos);
}

TEST(Cli, RunsG1InItsOwnLayout_WhenProfileIsG1) {
  const std::string dir = testing::TempDir() + "host_sim_cli_g1";
  std::filesystem::remove_all(dir);
  const AppRun r = run({"--profile", "g1", "--scene", "unimanual_translation", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("profile g1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("success        yes"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace teleop::host_sim
