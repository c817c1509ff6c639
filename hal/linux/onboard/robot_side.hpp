#pragma once
// What the onboard loop drives: a robot reached one way or another (the simulated one in this
// process, or a robot through its middleware), with the control core on the robot side. One
// call per tick: the operator's newest authenticated input in, the command out to the robot.

#include <cstdint>
#include <string>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "hal/linux/frame_mailbox.hpp"

namespace teleop::onboard {

class RobotSide {
 public:
  virtual ~RobotSide() = default;
  /// Runs one tick of the core on `in` and writes its command to the robot. Returns false
  /// when the robot side has ended the run (its time cap).
  virtual bool tick(const io::OperatorInput<double>& in) = 0;
  /// The GUI status frame of the last tick.
  virtual const io::Status<double>& status() const = 0;
  /// True when the base's measured speed is zero (within a tolerance): a stop has finished.
  virtual bool base_stopped() const = 0;
  /// The core's tick period [s].
  virtual double period_s() const = 0;
  /// Writes the run's files (the log is streamed; the report and pictures now), adding
  /// `extra_json` (JSON members, e.g. the link's counters) to the report. Returns an empty
  /// string on success, else one line naming what could not be written.
  virtual std::string finish(const std::string& extra_json) = 0;
  /// Where the robot's camera pictures go from now on (the operator page), from the robot
  /// side's own threads, never the tick's; nullptr: nowhere. A robot side without a camera
  /// ignores it. Call before the first tick.
  virtual void set_frame_sink(hal::FrameMailbox* /*sink*/) {}
};

}  // namespace teleop::onboard
