// The population of simulated operators: each drawn figure within its documented range
// and centred where documented, the same participant the same person, and on a scene
// different participants give different but plausible measures while the same one gives
// byte-identical output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/operator_population.hpp"
#include "host_sim/simulation.hpp"
#include "tests/host_sim/app_run.hpp"
#include "tests/host_sim/recording.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::host_sim {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(Population, EachFigureWithinItsRangeAndCentredAsDocumented) {
  std::vector<double> speed, tremor, reaction, overlap, distraction;
  for (std::uint32_t n = 0; n < 4000; ++n) {
    const OperatorStyle s = participant_style(n);
    ASSERT_GE(s.hand_speed_mps, 0.12);
    ASSERT_LE(s.hand_speed_mps, 0.45);
    ASSERT_GE(s.fine_speed_mps, 0.25 * s.hand_speed_mps - 1e-12);
    ASSERT_LE(s.fine_speed_mps, 0.40 * s.hand_speed_mps + 1e-12);
    ASSERT_GE(s.tremor_m, 2e-5);
    ASSERT_LE(s.tremor_m, 3e-4);
    ASSERT_GE(s.tremor_hz, 8.0);
    ASSERT_LE(s.tremor_hz, 12.0);
    ASSERT_GE(s.overshoot, 0.0);
    ASSERT_LE(s.overshoot, 0.15);
    ASSERT_GE(s.reaction_s, 0.15);
    ASSERT_LE(s.reaction_s, 0.90);
    ASSERT_GE(s.overlap, 0.0);
    ASSERT_LE(s.overlap, 1.0);
    ASSERT_GE(s.distraction_per_min, 0.0);
    ASSERT_LE(s.distraction_per_min, 1.5);
    speed.push_back(s.hand_speed_mps);
    tremor.push_back(s.tremor_m);
    reaction.push_back(s.reaction_s);
    overlap.push_back(s.overlap);
    distraction.push_back(s.distraction_per_min);
  }
  // Medians of the log-normals, the triangular's and the uniform's centres (4000 draws:
  // a few percent of sampling error).
  EXPECT_NEAR(median(speed), 0.25, 0.01);
  EXPECT_NEAR(median(tremor), 1e-4, 6e-6);
  EXPECT_NEAR(median(reaction), 0.30, 0.012);
  EXPECT_NEAR(median(overlap), 0.5, 0.02);
  EXPECT_NEAR(median(distraction), 0.75, 0.05);
}

TEST(Population, SameParticipantSamePerson_OthersDiffer) {
  const OperatorStyle a = participant_style(7);
  const OperatorStyle b = participant_style(7);
  EXPECT_EQ(participant_json(a), participant_json(b));
  EXPECT_NE(participant_json(a), participant_json(participant_style(8)));
  EXPECT_NE(participant_json(participant_style(0)), participant_json(participant_style(1)));
}

std::string measures_of(const std::string& dir) {
  return recording::read_bytes(dir + "/measures.json");
}

double number_after(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
}

TEST(Population, ParticipantsDifferPlausibly_TheSameOneIsByteIdentical) {
  // GIVEN six participants (three under the sanitizers) on the base-arm module (drive to a
  // table, pick up a cup)
  const int participants = test_support::test_scale() < 1.0 ? 3 : 6;
  std::vector<double> task_s, coordinated_s;
  for (int n = 1; n <= participants; ++n) {
    const std::string dir = recording::fresh_dir("participant_" + std::to_string(n));
    const app_testing::AppRun r =
        app_testing::run({"--scene", "base_arm", "--participant", std::to_string(n), "--out", dir});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string m = measures_of(dir);
    // THEN each completes the task without errors, as a careful person would
    EXPECT_NE(m.find("\"success\": true"), std::string::npos) << "participant " << n;
    EXPECT_EQ(number_after(m, "total"), 0.0) << "participant " << n;
    EXPECT_NE(m.find("\"participant\": " + std::to_string(n)), std::string::npos);
    EXPECT_NE(m.find("\"person\": {"), std::string::npos);
    task_s.push_back(number_after(m, "task_time_s"));
    coordinated_s.push_back(number_after(m, "coordinated_s"));
    if (n == 1) {
      // AND the same participant again gives the same bytes
      const std::string again = recording::fresh_dir("participant_1_again");
      ASSERT_EQ(
          app_testing::run({"--scene", "base_arm", "--participant", "1", "--out", again}).code, 0);
      EXPECT_EQ(measures_of(again), m);
    }
  }
  // AND they differ: task times spread by seconds, coordination by tenths of a second
  const auto [tmin, tmax] = std::minmax_element(task_s.begin(), task_s.end());
  const auto [cmin, cmax] = std::minmax_element(coordinated_s.begin(), coordinated_s.end());
  EXPECT_GT(*tmax - *tmin, 2.0);
  EXPECT_GT(*cmax - *cmin, 0.3);
}

TEST(Population, RefusedWithARecordingOrABadNumber) {
  app_testing::expect_bad({"--participant", "x"}, "--participant");
  app_testing::expect_bad({"--participant", "-1"}, "--participant");
  app_testing::expect_bad({"--operator", "rec.csv", "--participant", "3"}, "recorded");
}

}  // namespace
}  // namespace teleop::host_sim
