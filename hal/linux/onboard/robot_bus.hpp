#pragma once
// A real robot as the onboard program reaches it through its middleware: the newest state in,
// the tick's command out. One implementation per middleware (ROS 2 for TIAGo, Unitree SDK2
// for G1); DdsRobot puts the control core, the state watchdog and the run's files around it.
// Every call the tick makes returns at once: the state is read from a mailbox the middleware's
// thread fills, and the command is handed to a publisher thread.

#include <chrono>
#include <cstdint>
#include <string>

#include "firmware/io/command.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/io/tick_record.hpp"
#include "hal/linux/frame_mailbox.hpp"

namespace teleop::onboard {

/// One state of the robot as its middleware reported it.
struct BusState {
  io::RobotState<double> state;
  std::uint64_t stamp_ns = 0;  ///< the robot's own stamp of the state (header stamp, tick)
};

/// What the robot side hands out each tick: the core's command and its tick record (the study
/// topic), or a hold (`holding`: joints keep `command`'s positions, the base is stopped).
struct BusCommand {
  io::Command<double> command;
  io::TickRecord<double> record;
  std::uint64_t state_stamp_ns = 0;  ///< the stamp of the state the command was computed from
  bool holding = false;
};

class RobotBus {
 public:
  virtual ~RobotBus() = default;
  /// The newest state, when one newer than the last read has arrived (never waits).
  /// Returns false when there is nothing new.
  virtual bool read_state(BusState& out) = 0;
  /// Waits up to `timeout` for a state newer than the last read. The simulated clock's
  /// lockstep only; the real-time loop never calls it.
  virtual bool wait_state(std::chrono::milliseconds timeout) = 0;
  /// Why the newest refused state was refused (wrong robot, NaN, ...); empty when none was.
  virtual std::string refusal() const = 0;
  /// States received and refused so far.
  virtual std::uint64_t states_received() const = 0;
  virtual std::uint64_t states_refused() const = 0;
  /// Hands the tick's command to the publisher (never waits).
  virtual void post(const BusCommand& c) = 0;
  /// Waits until every posted command has been published (end of run, lockstep).
  virtual void flush() = 0;
  /// Brings the robot back to its own control before the program exits (G1: ramps the arm
  /// SDK's weight out while holding the last command); may take a second. Idempotent.
  virtual void release() = 0;
  /// One line for the start banner: middleware, robot, domain.
  virtual std::string describe() const = 0;
  /// A JSON object member ("\"bus\": {...}") of the middleware's counters for measures.json.
  virtual std::string counters_json() const = 0;
  /// Where the robot's camera pictures go (RobotSide::set_frame_sink); a bus without a
  /// camera topic ignores it.
  virtual void set_frame_sink(hal::FrameMailbox* /*sink*/) {}
};

}  // namespace teleop::onboard
