// The golden scenario against the committed traces, in double and in float. Bit-exactness
// across targets is the Q16.16 trace's guarantee (tests/targets, tools/check-targets). Float
// and double differ between targets in the last bits even with FMA contraction off (Eigen's
// NEON multiply-add is a fused intrinsic; glibc's atan2f, acosf, asinf differ on aarch64), and
// the IK amplifies that along the trace. So the discrete columns (tick, flags, clutch, homing,
// proximity) must match exactly, and every real value within a tolerance relative to
// max(1, |golden|), chosen from the largest x86-64/aarch64 difference measured (docs/targets.md):
//   double 1e-12: measured 4.3e-15 (l4, tick 2193); any change of a constant moves far more.
//   float  2e-3:  measured 2.2e-4 (l4, tick 2237: the float IK as the left arm reaches out); the
//                 double trace catches what is finer than that.
// A failure means the loop changed: if intended, run tools/regen-golden (on x86-64) and review
// the diff of tests/control/golden/.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "tests/control/golden_scenario.hpp"

namespace teleop::control {
namespace {

constexpr double kDoubleTolerance = 1e-12;
constexpr double kFloatTolerance = 2e-3;

std::vector<std::string> split(const char* row) {
  std::vector<std::string> out;
  std::string field;
  for (const char* p = row; *p != '\0'; ++p) {
    if (*p == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field.push_back(*p);
    }
  }
  out.push_back(field);
  return out;
}

bool is_discrete(const std::string& column) {
  static const char* const kDiscrete[] = {"tick",    "grip_l",    "grip_r", "active",
                                          "eng_l",   "eng_r",     "home_l", "home_r",
                                          "damping", "proximity", "limits", "input_flags"};
  for (const char* d : kDiscrete) {
    if (column == d) return true;
  }
  return false;
}

struct Worst {
  double diff = 0.0;  ///< largest |now - golden| / max(1, |golden|) over the real columns
  std::string column;
  int row = 0;
};

/// Runs the scenario in S and compares every row with the golden file; returns the worst
/// real difference (for the log: re-measuring the tolerance on a new target starts here).
template <class S>
Worst compare_with_golden(const char* file, double tolerance) {
  Worst worst;
  const std::string path = std::string(TELEOP_GOLDEN_DIR) + "/" + file;
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) {
    ADD_FAILURE() << "missing golden trace " << path << ": run tools/regen-golden";
    return worst;
  }
  char line[4096];
  if (std::fgets(line, sizeof line, f) == nullptr) {
    ADD_FAILURE() << path << " is empty";
    std::fclose(f);
    return worst;
  }
  line[std::strcspn(line, "\n")] = '\0';
  EXPECT_STREQ(line, golden::header());
  const std::vector<std::string> columns = split(golden::header());
  int rows = 0;
  int mismatches = 0;
  golden::run<S>([&](const char* row) {
    ++rows;
    if (std::fgets(line, sizeof line, f) == nullptr) {
      ++mismatches;
      return;
    }
    line[std::strcspn(line, "\n")] = '\0';
    const std::vector<std::string> want = split(line);
    const std::vector<std::string> got = split(row);
    bool bad = want.size() != got.size() || got.size() != columns.size();
    for (std::size_t j = 0; !bad && j < got.size(); ++j) {
      if (is_discrete(columns[j])) {
        bad = got[j] != want[j];
        continue;
      }
      const double g = std::strtod(got[j].c_str(), nullptr);
      const double w = std::strtod(want[j].c_str(), nullptr);
      if (std::isnan(g) || std::isnan(w)) {
        bad = std::isnan(g) != std::isnan(w);
        continue;
      }
      const double d = std::fabs(g - w) / std::fmax(1.0, std::fabs(w));
      if (d > worst.diff) worst = {d, columns[j], rows - 1};
      bad = !(d <= tolerance);
    }
    if (bad && ++mismatches <= 5) {
      ADD_FAILURE() << file << " row " << rows << "\n  golden: " << line << "\n  now:    " << row;
    }
  });
  EXPECT_EQ(std::fgets(line, sizeof line, f), nullptr) << file << " has extra rows";
  std::fclose(f);
  EXPECT_EQ(rows, static_cast<int>(golden::kTicks));
  EXPECT_EQ(mismatches, 0) << file << ": rows outside the tolerance " << tolerance;
  return worst;
}

void report(const Worst& w) {
  ::testing::Test::RecordProperty("max_relative_difference", std::to_string(w.diff));
  if (w.diff == 0.0) {
    std::printf("largest real difference from the golden trace: 0 (identical)\n");
  } else {
    std::printf("largest real difference from the golden trace: %.3g (column %s, tick %d)\n",
                w.diff, w.column.c_str(), w.row);
  }
}

TEST(Golden, TiagoDoubleTrace_MatchesGolden_WithinTolerance) {
  report(compare_with_golden<double>(golden::kDoubleFile, kDoubleTolerance));
}

TEST(Golden, TiagoFloatTrace_MatchesGolden_WithinTolerance) {
  report(compare_with_golden<float>(golden::kFloatFile, kFloatTolerance));
}

}  // namespace
}  // namespace teleop::control
