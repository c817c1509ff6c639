#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "tests/control/golden_scenario.hpp"

namespace teleop::control {
namespace {

/// Regenerates the scenario in memory and compares it row by row with the committed trace.
/// A difference means the loop's behaviour changed: if intended, run tools/regen-golden and
/// review the diff of tests/control/golden/tiago_trace.csv.
TEST(Golden, TiagoTraceMatchesExactly) {
  std::FILE* f = std::fopen(TELEOP_GOLDEN_DIR "/tiago_trace.csv", "r");
  ASSERT_NE(f, nullptr) << "missing golden trace: run tools/regen-golden";
  char line[4096];
  ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);
  line[std::strcspn(line, "\n")] = '\0';
  EXPECT_STREQ(line, golden::header());
  int rows = 0;
  int mismatches = 0;
  golden::run([&](const char* row) {
    ++rows;
    if (std::fgets(line, sizeof line, f) == nullptr) {
      ++mismatches;
      return;
    }
    line[std::strcspn(line, "\n")] = '\0';
    if (std::strcmp(line, row) != 0 && ++mismatches <= 5) {
      ADD_FAILURE() << "row " << rows << "\n  golden: " << line << "\n  now:    " << row;
    }
  });
  EXPECT_EQ(std::fgets(line, sizeof line, f), nullptr) << "golden trace has extra rows";
  std::fclose(f);
  EXPECT_EQ(rows, static_cast<int>(golden::kTicks));
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace teleop::control
