#include "host_sim/csv_operator.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace teleop::host_sim {

namespace {
constexpr std::array<const char*, 13> kHandFields{"px",    "py",    "pz",       "qw",      "qx",
                                                  "qy",    "qz",    "grip",     "trigger", "menu",
                                                  "pad_x", "pad_y", "pad_press"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();
  }
  return out;
}

bool to_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return !s.empty() && r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}
}  // namespace

std::vector<std::string> operator_csv_columns() {
  std::vector<std::string> c{"t",       "head_qw", "head_qx", "head_qy",
                             "head_qz", "head_px", "head_py", "head_pz"};
  for (const char* side : {"left_", "right_"}) {
    for (const char* f : kHandFields) {
      c.push_back(std::string(side) + f);
    }
  }
  return c;
}

CsvLoad parse_operator_csv(const std::string& text, const std::string& name) {
  CsvLoad load;
  const std::vector<std::string> columns = operator_csv_columns();
  std::map<std::string, std::size_t> index;  // column name -> position in the file
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  std::size_t width = 0;
  auto fail = [&](const std::string& msg) {
    load.rows.clear();
    load.error = name + ":" + std::to_string(line_no) + ": " + msg;
    return load;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') {
      continue;
    }
    const std::vector<std::string> cells = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        index[cells[i]] = i;
      }
      for (const std::string& c : columns) {
        if (index.count(c) == 0) {
          return fail("header misses column '" + c + "'");
        }
      }
      width = cells.size();
      have_header = true;
      continue;
    }
    if (cells.size() != width) {
      return fail("expected " + std::to_string(width) + " fields, found " +
                  std::to_string(cells.size()));
    }
    std::map<std::string, double> v;
    for (const std::string& c : columns) {
      double x = 0.0;
      if (!to_number(cells[index[c]], x)) {
        return fail("column '" + c + "' is not a number: '" + cells[index[c]] + "'");
      }
      v[c] = x;
    }
    CsvRow row;
    row.t_s = v["t"];
    if (row.t_s < 0.0 || (!load.rows.empty() && row.t_s < load.rows.back().t_s)) {
      return fail("t must be >= 0 and non-decreasing");
    }
    io::OperatorInput<double>& s = row.input;
    s.head.pose.orientation_wxyz = {v["head_qw"], v["head_qx"], v["head_qy"], v["head_qz"]};
    s.head.pose.position_m = {v["head_px"], v["head_py"], v["head_pz"]};
    s.head.tracked = true;
    for (std::size_t side = 0; side < 2; ++side) {
      const std::string p = side == 0 ? "left_" : "right_";
      io::ControllerInput<double>& h = s.hands[side];
      h.pose.pose.position_m = {v[p + "px"], v[p + "py"], v[p + "pz"]};
      h.pose.pose.orientation_wxyz = {v[p + "qw"], v[p + "qx"], v[p + "qy"], v[p + "qz"]};
      h.pose.tracked = true;
      for (const char* b : {"grip", "trigger"}) {
        if (v[p + b] < 0.0 || v[p + b] > 1.0) {
          return fail("column '" + p + b + "' must be in [0, 1]");
        }
      }
      for (const char* b : {"menu", "pad_press"}) {
        if (v[p + b] != 0.0 && v[p + b] != 1.0) {
          return fail("column '" + p + b + "' must be 0 or 1");
        }
      }
      for (const char* b : {"pad_x", "pad_y"}) {
        if (v[p + b] < -1.0 || v[p + b] > 1.0) {
          return fail("column '" + p + b + "' must be in [-1, 1]");
        }
      }
      h.grip = v[p + "grip"];
      h.trigger = v[p + "trigger"];
      h.menu = v[p + "menu"] != 0.0;
      h.pad = {v[p + "pad_x"], v[p + "pad_y"]};
      h.pad_pressed = v[p + "pad_press"] != 0.0;
    }
    load.rows.push_back(row);
  }
  if (!have_header) {
    ++line_no;
    return fail("no header row");
  }
  if (load.rows.empty()) {
    return fail("no data rows");
  }
  return load;
}

CsvLoad load_operator_csv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    CsvLoad load;
    load.error = path + ": cannot open the operator file";
    return load;
  }
  std::ostringstream s;
  s << f.rdbuf();
  return parse_operator_csv(s.str(), path);
}

CsvOperator::CsvOperator(std::vector<CsvRow> rows, double rig_rate_hz)
    : rows_(std::move(rows)), rig_rate_hz_(rig_rate_hz) {}

void CsvOperator::sample(const Observation& obs, io::OperatorInput<double>& in) {
  // Rows that have started by now; the last of them is the held state.
  bool changed = false;
  while (next_ < rows_.size() && rows_[next_].t_s <= obs.t_s + 1e-9) {
    ++next_;
    changed = true;
  }
  done_ = next_ >= rows_.size();
  if (next_ == 0) {
    return;  // before the first row the rig has sent nothing
  }
  const auto frame = static_cast<std::uint32_t>(std::floor(obs.t_s * rig_rate_hz_ + 1e-9));
  if (started_ && !changed && frame == last_frame_) {
    return;
  }
  started_ = true;
  last_frame_ = frame;
  const std::uint32_t seq = in.sequence + 1;
  in = rows_[next_ - 1].input;
  in.sequence = seq;
}

}  // namespace teleop::host_sim
