#pragma once
// A recorded operator: plays an operator CSV back (format in docs/host_sim.md). Each row is
// the rig's state from its time t on, held until the next row; the rig keeps streaming that
// state at its frame rate, as a real rig streams a still controller.

#include <string>
#include <vector>

#include "host_sim/operator.hpp"

namespace teleop::host_sim {

/// One row: the time it starts [s] and the sample it holds (sequence unused).
struct CsvRow {
  double t_s = 0.0;
  io::OperatorInput<double> input{};
};

struct CsvLoad {
  std::vector<CsvRow> rows;
  std::string error;  ///< "FILE:LINE: what is wrong", empty when loaded
  bool ok() const noexcept { return error.empty(); }
};

/// The column names, in the order `host_sim` writes them.
std::vector<std::string> operator_csv_columns();

/// Parses CSV text (`name` only labels the messages). Needs the header row with every
/// column (any order); each data row needs a number in each column, t non-decreasing,
/// buttons 0 or 1, pads in [-1, 1], grip and trigger in [0, 1]. Empty lines and lines
/// starting with '#' are skipped.
CsvLoad parse_operator_csv(const std::string& text, const std::string& name);
/// Reads and parses a file; a missing file is an error like a malformed row.
CsvLoad load_operator_csv(const std::string& path);

class CsvOperator final : public Operator {
 public:
  explicit CsvOperator(std::vector<CsvRow> rows, double rig_rate_hz = 90.0);
  void sample(const Observation& obs, io::OperatorInput<double>& in) override;
  bool finished() const override { return done_; }

 private:
  std::vector<CsvRow> rows_;
  double rig_rate_hz_;
  std::size_t next_ = 0;
  std::uint32_t last_frame_ = 0;
  bool started_ = false;
  bool done_ = false;
};

}  // namespace teleop::host_sim
