// Determinism: the same scene, operator and seed give byte-identical log.csv files; another
// seed gives a different one (the seed does reach the run).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host_sim/app.hpp"

namespace teleop::host_sim {
namespace {

std::string run_log(const std::string& name, const std::string& seed) {
  const std::string dir = testing::TempDir() + "host_sim_det_" + name;
  std::filesystem::remove_all(dir);
  std::ostringstream out, err;
  const int code = run_app({"--scene", "laundry", "--operator", "coordinated", "--seconds", "20",
                            "--seed", seed, "--out", dir},
                           out, err);
  EXPECT_EQ(code, 0) << err.str();
  std::ifstream f(dir + "/log.csv", std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Determinism, LogsAreByteIdentical_WhenSameSceneOperatorAndSeed) {
  const std::string a = run_log("a", "7");
  const std::string b = run_log("b", "7");
  ASSERT_GT(a.size(), 100000U);  // 20 s at 500 Hz: 10,000 rows
  EXPECT_EQ(a, b);
}

TEST(Determinism, LogsDiffer_WhenSeedDiffers) {
  EXPECT_NE(run_log("c", "7"), run_log("d", "8"));
}

}  // namespace
}  // namespace teleop::host_sim
