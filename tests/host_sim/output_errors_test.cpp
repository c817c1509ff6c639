// Outputs that cannot be written: a full disk (/dev/full standing in for each output file)
// or an output directory that is a file ends the program with exit code 1 and one line that
// names the file and the system's reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include "host_sim/app.hpp"
#include "tests/host_sim/app_run.hpp"
#include "tests/host_sim/recording.hpp"

namespace teleop::host_sim {
namespace {

using app_testing::AppRun;
using app_testing::run;
using recording::fresh_dir;
using recording::write_file;

void expect_write_error(const AppRun& r, const std::string& path, const std::string& reason) {
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + path + ": " + reason), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

class FullDisk : public testing::TestWithParam<const char*> {};

TEST_P(FullDisk, Exit1NamingTheFile_WhenAnOutputHitsAFullDisk) {
  if (!std::filesystem::exists("/dev/full")) {
    GTEST_SKIP() << "no /dev/full";
  }
  // GIVEN an output directory where one output is /dev/full (every write fails: ENOSPC)
  const std::string dir = fresh_dir(std::string("full_") + GetParam());
  const std::string path = dir + "/" + GetParam();
  std::filesystem::create_symlink("/dev/full", path);
  // WHEN host_sim runs a short scene into it
  const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "0.2", "--out", dir});
  // THEN it fails with that file's name and the reason
  expect_write_error(r, path, "No space left on device");
  EXPECT_EQ(r.out.find("outputs"), std::string::npos) << "no summary after a failed output";
}

INSTANTIATE_TEST_SUITE_P(EveryOutput, FullDisk,
                         testing::Values("log.csv", "measures.json", "topdown.png", "gui.png"));

TEST(OutputErrors, Exit1NamingTheFile_WhenTheVideoOrTheEventIndexHitsAFullDisk) {
  if (!std::filesystem::exists("/dev/full")) {
    GTEST_SKIP() << "no /dev/full";
  }
  for (const std::string name : {"run.mp4", "events/events.csv"}) {
    const std::string dir = fresh_dir("full_pictures");
    std::filesystem::create_directories(dir + "/events");
    const std::string path = dir + "/" + name;
    std::filesystem::create_symlink("/dev/full", path);
    const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "0.2", "--video",
                          "--video-fps", "10", "--out", dir});
    expect_write_error(r, path, "No space left on device");
    EXPECT_EQ(r.out.find("outputs"), std::string::npos) << "no summary after a failed output";
  }
}

TEST(OutputErrors, VideoAndEventsAreWritten_WhenAsked) {
  const std::string dir = fresh_dir("video_run");
  const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "1", "--video",
                        "--video-fps", "10", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::file_size(dir + "/run.mp4") > 0U);
  // 1 s at 10 frames a second: frames at 0.0, 0.1, ... 1.0 s, the last the end state.
  EXPECT_NE(r.out.find("run.mp4: 11 frames at 10 fps"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/events/events.csv"));
  EXPECT_EQ(run({"--serve", "ros2", "--video"}).code, 2);
}

TEST(OutputErrors, Exit1NamingTheFile_WhenAnOutputPathIsADirectory) {
  const std::string dir = fresh_dir("output_is_dir");
  std::filesystem::create_directories(dir + "/measures.json");
  const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "0.2", "--out", dir});
  expect_write_error(r, dir + "/measures.json", "Is a directory");
}

TEST(OutputErrors, Exit1NamingTheDirectory_WhenTheOutputDirectoryIsAFile) {
  const std::string dir = fresh_dir("out_is_file");
  const std::string file = write_file(dir + "/plain", "not a directory\n");
  for (const std::string& out : {file, file + "/sub"}) {
    const AppRun r = run({"--scene", "unimanual_translation", "--seconds", "0.2", "--out", out});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("'" + out + "'"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
}

TEST(OutputErrors, Exit1_WhenTheStandardOutputCannotBeWritten) {
  // GIVEN an output stream that fails every write (as stdout on a full disk does)
  std::ostream broken(nullptr);
  std::ostringstream err;
  // WHEN host_sim prints its help there
  const int code = run_app({"--help"}, broken, err);
  // THEN the failure is reported, not hidden behind exit code 0
  EXPECT_EQ(code, 1);
  EXPECT_EQ(err.str(), "host_sim: cannot write the standard output\n");
}

}  // namespace
}  // namespace teleop::host_sim
