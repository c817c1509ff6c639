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

  bool ok() const noexcept { return file_ != nullptr; }
  /// One row: the tick's record (commands, flags) and the robot's state after the tick.
  void write(double t_s, const io::TickRecord<double>& rec, const io::RobotState<double>& st,
             int errors);

  /// The header line (without the newline), for tests and docs.
  static std::string header();

 private:
  std::FILE* file_ = nullptr;
  std::string row_;
};

}  // namespace teleop::host_sim
