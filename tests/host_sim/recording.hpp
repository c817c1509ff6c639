#pragma once
// Test recordings and logs: operator CSV text for a still, tracked rig with some columns
// changed per row, written to a file when a test runs the app on it, and one column of a
// run's log.csv read back by name.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/csv_operator.hpp"

namespace teleop::host_sim::recording {

/// One row: the columns that differ from the still rig (identity quaternions, head at
/// 1.6 m, hands at 1.1 m either side, buttons released); values are written as given.
using Row = std::map<std::string, std::string>;

/// The header (every required column, then `extra`), then one line per row.
inline std::string csv_text(const std::vector<Row>& rows,
                            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> cols = operator_csv_columns();
  cols.insert(cols.end(), extra.begin(), extra.end());
  const std::map<std::string, std::string> still{
      {"head_qw", "1"},   {"left_qw", "1"},    {"right_qw", "1"},   {"head_py", "1.6"},
      {"left_py", "1.1"}, {"right_py", "1.1"}, {"left_px", "-0.2"}, {"right_px", "0.2"}};
  std::ostringstream s;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    s << (i != 0 ? "," : "") << cols[i];
  }
  s << "\n";
  for (const Row& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const auto set = r.find(cols[i]);
      const auto base = still.find(cols[i]);
      s << (i != 0 ? "," : "")
        << (set != r.end()        ? set->second
            : base != still.end() ? base->second
                                  : "0");
    }
    s << "\n";
  }
  return s.str();
}

/// A fresh directory under the test temp directory (the process id in its name, so that
/// test processes run in parallel never share one).
inline std::string fresh_dir(const std::string& name) {
  std::string d = testing::TempDir();
  d.append("host_sim_").append(std::to_string(::getpid())).append("_").append(name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The whole file at `path` (empty when it cannot be read).
inline std::string read_bytes(const std::string& path) {
  std::string out;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    return out;
  }
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    out.append(buf, n);
  }
  std::fclose(f);
  return out;
}

inline std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// Column `name` of DIR/log.csv, one value per tick (empty when the column is missing).
inline std::vector<double> log_column(const std::string& dir, const std::string& name) {
  std::ifstream log(dir + "/log.csv");
  std::string line;
  std::getline(log, line);
  std::size_t col = 0;
  bool found = false;
  std::istringstream header(line);
  for (std::string cell; std::getline(header, cell, ','); ++col) {
    if (cell == name) {
      found = true;
      break;
    }
  }
  std::vector<double> out;
  while (found && std::getline(log, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= col; ++i) {
      std::getline(row, cell, ',');
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace teleop::host_sim::recording
