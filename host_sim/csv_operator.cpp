#include "host_sim/csv_operator.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "firmware/protocol/operator_input_packet.hpp"
#include "host_sim/run_limits.hpp"

namespace teleop::host_sim {

namespace {
constexpr std::array<const char*, 13> kHandFields{"px",    "py",    "pz",       "qw",      "qx",
                                                  "qy",    "qz",    "grip",     "trigger", "menu",
                                                  "pad_x", "pad_y", "pad_press"};
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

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

enum class NumberParse { kOk, kNotANumber, kNotFinite };

NumberParse to_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (s.empty() || r.ptr != end ||
      (r.ec != std::errc() && r.ec != std::errc::result_out_of_range)) {
    return NumberParse::kNotANumber;
  }
  // from_chars reads "inf", "nan" and 1e999 (out of range): a number, but not a usable one.
  return r.ec == std::errc() && std::isfinite(v) ? NumberParse::kOk : NumberParse::kNotFinite;
}

/// The shortest text that reads back as `v` (a float bound prints as "1.01", not its double).
template <class T>
std::string num_text(T v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), r.ptr};
}

/// "column 'COLUMN' WHAT 'CELL'": a message about one field.
std::string column_message(const std::string& column, std::string_view what,
                           const std::string& cell) {
  std::string e = "column '";
  e.append(column).append("' ").append(what).append(" '").append(cell).append("'");
  return e;
}

/// `x` as the packet carries it (binary32, rounded to nearest) within [lo, hi]: the
/// decoder's own check, so a value passes here exactly when it would pass on the wire.
bool in_wire_range(double x, float lo, float hi) {
  constexpr auto kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
  if (!(x >= -kFloatMax && x <= kFloatMax)) {
    return false;
  }
  const auto f = static_cast<float>(x);
  return f >= lo && f <= hi;
}

/// The one line for a value outside its range.
template <class T>
std::string range_error(const std::string& column, const std::string& cell, T lo, T hi,
                        const char* what) {
  std::string e = "column '";
  e.append(column).append("' = ").append(cell).append(" is out of range: ").append(what);
  e.append(" in [").append(num_text(lo)).append(", ").append(num_text(hi)).append("]");
  return e;
}

/// Checks one row's values against the operator-input packet's ranges, so that a recording
/// holds only what the robot would accept over the wire. Empty when all are in range.
std::string check_ranges(const std::map<std::string, double>& v,
                         const std::map<std::string, std::string>& cells) {
  using protocol::kMaxPositionM;
  using protocol::kMaxQuatComponent;
  for (const auto& entry : v) {
    const std::string& c = entry.first;
    const double x = entry.second;
    const std::string& cell = cells.at(c);
    const auto ends_with = [&c](std::string_view suffix) {
      return c.size() >= suffix.size() &&
             c.compare(c.size() - suffix.size(), suffix.size(), suffix.data(), suffix.size()) == 0;
    };
    const auto wire = [&](float lo, float hi, const char* what) {
      return in_wire_range(x, lo, hi) ? std::string() : range_error(c, cell, lo, hi, what);
    };
    std::string e;
    if (c == "t") {
      if (!(x >= 0.0 && x <= kMaxRunSeconds)) {
        e = range_error(c, cell, 0.0, kMaxRunSeconds, "t [s] must be");
        e.append(" (the longest run, as for --seconds)");
      }
    } else if (ends_with("_px") || ends_with("_py") || ends_with("_pz")) {
      e = wire(-kMaxPositionM, kMaxPositionM, "a position [m] must be");
    } else if (ends_with("_qw") || ends_with("_qx") || ends_with("_qy") || ends_with("_qz")) {
      e = wire(-kMaxQuatComponent, kMaxQuatComponent, "a quaternion component must be");
    } else if (ends_with("_grip") || ends_with("_trigger")) {
      e = wire(0.0F, 1.0F, "it must be");
    } else if (ends_with("_pad_x") || ends_with("_pad_y")) {
      e = wire(-1.0F, 1.0F, "it must be");
    } else if (x != 0.0 && x != 1.0) {  // menu, pad_press, dropout
      e = column_message(c, "must be 0 or 1, got", cell);
    }
    if (!e.empty()) {
      return e;
    }
  }
  return {};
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
  std::vector<std::string> columns = operator_csv_columns();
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
    if (line_no == 1 && line.compare(0, kUtf8Bom.size(), kUtf8Bom) == 0) {
      line.erase(0, kUtf8Bom.size());  // spreadsheets save UTF-8 CSV with a byte-order mark
    }
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') {
      continue;
    }
    const std::vector<std::string> cells = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto [at, inserted] = index.emplace(cells[i], i);
        if (!inserted) {
          std::string e = "column '";
          e.append(cells[i]).append("' appears twice (fields ");
          e.append(std::to_string(at->second + 1)).append(" and ").append(std::to_string(i + 1));
          return fail(e.append(")"));
        }
      }
      for (const std::string& c : columns) {
        if (index.count(c) == 0) {
          return fail("header misses column '" + c + "'");
        }
      }
      if (index.count(kDropoutColumn) != 0) {
        columns.emplace_back(kDropoutColumn);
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
    std::map<std::string, std::string> cell_of;
    for (const std::string& c : columns) {
      const std::string& cell = cells[index[c]];
      double x = 0.0;
      switch (to_number(cell, x)) {
        case NumberParse::kOk:
          break;
        case NumberParse::kNotANumber:
          return fail(column_message(c, "is not a number:", cell));
        case NumberParse::kNotFinite:
          return fail(column_message(c, "must be a finite number, got", cell));
      }
      v[c] = x;
      cell_of[c] = cell;
    }
    if (const std::string e = check_ranges(v, cell_of); !e.empty()) {
      return fail(e);
    }
    CsvRow row;
    row.t_s = v["t"];
    if (!load.rows.empty() && row.t_s < load.rows.back().t_s) {
      return fail("t must be non-decreasing");
    }
    row.dropout = v.count(kDropoutColumn) != 0 && v[kDropoutColumn] != 0.0;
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
  // Rows that have started by now; the last of them is the held state. A row that shares
  // its t with the one before waits for the next tick, so that it does not hide that one.
  bool changed = false;
  while (next_ < rows_.size() && rows_[next_].t_s <= obs.t_s + 1e-9) {
    if (changed && rows_[next_].t_s == rows_[next_ - 1].t_s) {
      break;
    }
    ++next_;
    changed = true;
  }
  done_ = next_ >= rows_.size();
  if (next_ == 0 || rows_[next_ - 1].dropout) {
    return;  // before the first row, and during a dropout, the rig sends nothing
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
