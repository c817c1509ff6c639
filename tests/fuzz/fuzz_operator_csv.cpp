// An operator CSV of any bytes: parse_operator_csv never crashes or trips a sanitizer, and
// what it loads keeps its contract: rows or an error, never both or neither; t finite,
// non-negative and non-decreasing; grip and trigger in [0, 1]; pads in [-1, 1].

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "host_sim/csv_operator.hpp"

namespace {
bool within(double v, double lo, double hi) {
  return v >= lo && v <= hi;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace h = teleop::host_sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const h::CsvLoad load = h::parse_operator_csv(text, "fuzz.csv");
  if (load.ok() == load.rows.empty()) {
    std::abort();
  }
  double t_s = 0.0;
  for (const h::CsvRow& row : load.rows) {
    if (!std::isfinite(row.t_s) || row.t_s < t_s) {
      std::abort();
    }
    t_s = row.t_s;
    for (const auto& hand : row.input.hands) {
      if (!within(hand.grip, 0.0, 1.0) || !within(hand.trigger, 0.0, 1.0) ||
          !within(hand.pad[0], -1.0, 1.0) || !within(hand.pad[1], -1.0, 1.0)) {
        std::abort();
      }
    }
  }
  return 0;
}
