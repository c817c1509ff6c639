#pragma once
// A recorded operator: plays an operator CSV back (format in docs/host_sim.md). Each row is
// the rig's state from its time t on, held until the next row; the rig keeps streaming that
// state at its frame rate, as a real rig streams a still controller. A row marked as a
// dropout sends nothing until the next row, so the core's link watchdog sees the loss.

#include <string>
#include <vector>

#include "host_sim/operator.hpp"

namespace teleop::host_sim {

/// One row: the time it starts [s] and the sample it holds (sequence unused).
struct CsvRow {
  double t_s = 0.0;
  io::OperatorInput<double> input{};
  bool dropout = false;  ///< from t_s to the next row the rig sends nothing (`input` unused)
};

struct CsvLoad {
  std::vector<CsvRow> rows;
  std::string error;  ///< "FILE:LINE: what is wrong", empty when loaded
  bool ok() const noexcept { return error.empty(); }
};

/// The required column names, in the order `host_sim` writes them.
std::vector<std::string> operator_csv_columns();

/// The optional column that marks a recorded dropout (0 or 1; absent: no dropouts).
inline constexpr const char* kDropoutColumn = "dropout";

/// Parses CSV text (`name` only labels the messages). Needs the header row with every
/// required column (any order, each name once, a UTF-8 byte-order mark allowed); each data
/// row needs a finite number in each column, t in [0, kMaxRunSeconds] and non-decreasing,
/// buttons and `dropout` 0 or 1, and the operator-input packet's ranges: positions within
/// ±protocol::kMaxPositionM, quaternion components within ±protocol::kMaxQuatComponent,
/// pads in [-1, 1], grip and trigger in [0, 1]. Empty lines and lines starting with '#'
/// are skipped. Errors are "NAME:LINE: what is wrong", naming the column.
CsvLoad parse_operator_csv(const std::string& text, const std::string& name);
/// Reads and parses a file; a missing file is an error like a malformed row.
CsvLoad load_operator_csv(const std::string& path);

/// Plays rows back: the latest row that has started is held and streamed at `rig_rate_hz`.
/// Every row is played for at least one tick: rows that share a `t` are played one per tick
/// in file order (so a press and its release on one `t` make a one-tick press), the rows
/// after them keep their own times. A dropout row streams nothing.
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
