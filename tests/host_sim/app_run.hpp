#pragma once
// Runs host_sim's app in-process for the CLI tests: its exit code and what it printed, and
// the check every bad argument must pass (exit code 2, one line naming the problem).

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/app.hpp"

namespace teleop::host_sim::app_testing {

struct AppRun {
  int code;
  std::string out, err;
};

inline AppRun run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = run_app(args, out, err);
  return {code, out.str(), err.str()};
}

inline void expect_bad(const std::vector<std::string>& args, const std::string& fragment) {
  const AppRun r = run(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

}  // namespace teleop::host_sim::app_testing
