// Recorded operators through the whole program: a recorded dropout is seen by the core as a
// lost link, a press and its release on one t still engage the arm, and a recording cannot
// set a run longer than --seconds may.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/host_sim/app_run.hpp"
#include "tests/host_sim/recording.hpp"

namespace teleop::host_sim {
namespace {

using app_testing::AppRun;
using app_testing::expect_bad;
using app_testing::run;
using recording::csv_text;
using recording::fresh_dir;
using recording::log_column;
using recording::write_file;

constexpr double kTickS = 0.002;  // TIAGo's core at 500 Hz

/// True when every tick in [from_s, to_s) has `column` equal to `value`.
bool all_equal(const std::vector<double>& column, double from_s, double to_s, double value) {
  const auto b = static_cast<std::size_t>(from_s / kTickS);
  const auto e = std::min(column.size(), static_cast<std::size_t>(to_s / kTickS));
  return b < e && std::all_of(column.begin() + static_cast<std::ptrdiff_t>(b),
                              column.begin() + static_cast<std::ptrdiff_t>(e),
                              [value](double v) { return v == value; });
}

TEST(RecordedOperator, CoreReportsLinkLost_DuringARecordedDropout) {
  // GIVEN a recording whose rig streams for 1 s, drops out for 1 s, then streams again
  const std::string dir = fresh_dir("dropout");
  const std::string rec = write_file(
      dir + "/rec.csv",
      csv_text({{{"t", "0"}}, {{"t", "1.0"}, {"dropout", "1"}}, {{"t", "2.0"}}}, {"dropout"}));
  // WHEN host_sim plays it for 3 s
  const AppRun r = run({"--operator", rec, "--seconds", "3", "--out", dir + "/out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<double> lost = log_column(dir + "/out", "input_lost");
  ASSERT_EQ(lost.size(), 1500U);
  // THEN the link is up before, lost once the 100 ms watchdog ran out, and up again after
  EXPECT_TRUE(all_equal(lost, 0.0, 1.0, 0.0));
  EXPECT_TRUE(all_equal(lost, 1.0 + 0.1 + 2 * kTickS, 2.0, 1.0));
  EXPECT_TRUE(all_equal(lost, 2.0 + 2 * kTickS, 3.0, 0.0));
}

TEST(RecordedOperator, PressEngagesTheArm_WhenItsReleaseHasTheSameT) {
  // GIVEN a right grip pressed and released at the same t (a momentary click)
  const std::string dir = fresh_dir("tie_press");
  const std::string rec =
      write_file(dir + "/rec.csv", csv_text({{{"t", "0"}},
                                             {{"t", "0.5"}, {"right_grip", "1"}},
                                             {{"t", "0.5"}, {"right_grip", "0"}}}));
  // WHEN host_sim plays it
  const AppRun r = run({"--operator", rec, "--seconds", "1", "--out", dir + "/out"});
  ASSERT_EQ(r.code, 0) << r.err;
  // THEN the press toggled the (toggle-mode) clutch: the right arm is engaged from then on
  const std::vector<double> engaged = log_column(dir + "/out", "right_engaged");
  EXPECT_TRUE(all_equal(engaged, 0.0, 0.5, 0.0));
  EXPECT_TRUE(all_equal(engaged, 0.5 + 2 * kTickS, 1.0, 1.0));
}

TEST(RecordedOperator, Exit2WithLine_WhenLastRowSetsARunBeyondTheCap) {
  const std::string dir = fresh_dir("huge_t");
  for (const char* t : {"1e6", "1e300"}) {
    const std::string rec = write_file(dir + "/rec.csv", csv_text({{{"t", "0"}}, {{"t", t}}}));
    expect_bad({"--operator", rec, "--out", dir + "/out"}, "rec.csv:3: column 't'");
  }
}

TEST(RecordedOperator, Exit2WithLine_WhenLastRowTimeIsInfinite) {
  const std::string dir = fresh_dir("inf_t");
  const std::string rec = write_file(dir + "/rec.csv", csv_text({{{"t", "0"}}, {{"t", "inf"}}}));
  expect_bad({"--operator", rec, "--out", dir + "/out"}, "rec.csv:3: column 't' must be a finite");
}

}  // namespace
}  // namespace teleop::host_sim
