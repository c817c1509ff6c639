#pragma once
// log.csv: one row per tick, in the columns docs/host_sim.md describes.
// Numbers are written with std::to_chars at fixed precision, so that the file is the same
// byte for byte on every run and the writer costs little per tick.

#include <cstdio>
#include <string>

#include "firmware/io/robot_state.hpp"
#include "firmware/io/status.hpp"
#include "firmware/io/tick_record.hpp"

namespace teleop::host_sim {

class TickLog {
 public:
  /// Opens `path` for writing and writes the header; ok() says whether it worked.
  explicit TickLog(const std::string& path);
  ~TickLog();
  TickLog(const TickLog&) = delete;
  TickLog& operator=(const TickLog&) = delete;

  /// False once opening or any write failed (the first failure is kept in error()).
  bool ok() const noexcept { return error_.empty(); }
  /// "cannot write PATH: REASON" for the first failure; empty while ok().
  const std::string& error() const noexcept { return error_; }
  /// One row: the tick's record (commands, flags) and the robot's state after the tick.
  /// Does nothing once a write has failed.
  void write(double t_s, const io::TickRecord<double>& rec, const io::RobotState<double>& st,
             int errors);
  /// Flushes and closes the file; false (with error()) when that or an earlier write
  /// failed. Idempotent; the destructor closes without reporting.
  bool close();

  /// The header line (without the newline), for tests and docs.
  static std::string header();

 private:
  void fail(int errno_value);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string row_;
  std::string error_;
};

}  // namespace teleop::host_sim
