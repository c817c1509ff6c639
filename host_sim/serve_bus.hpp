#pragma once
// host_sim --serve: the simulated robot on its real middleware, with no core inside. A
// ServeBus publishes the plant's state on the robot's own topics (ROS 2 for TIAGo, Unitree
// SDK2 for G1) and collects the commands a robot side (teleop_onboard --robot ...) publishes
// there, with the core's tick record from the study topic, so the run is measured as usual.

#include <chrono>
#include <cstdint>
#include <string>

#include "firmware/io/command.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/io/tick_record.hpp"

namespace teleop::host_sim {

/// The core's tick record as the study topic carried it.
struct ServedTick {
  io::TickRecord<double> record;
  std::uint64_t state_stamp_ns = 0;  ///< the stamp of the state the core used
};

class ServeBus {
 public:
  virtual ~ServeBus() = default;
  /// Publishes the robot's state, stamped `stamp_ns` (the simulated time).
  virtual void publish_state(const io::RobotState<double>& state, std::uint64_t stamp_ns) = 0;
  /// Folds every command received since the last call into `command` (each topic carries a
  /// part: an arm, the torso, the base...; a part not received keeps its value). Returns
  /// true when anything was received.
  virtual bool take_command(io::Command<double>& command) = 0;
  /// The oldest tick record not yet taken, in arrival order.
  virtual bool take_tick(ServedTick& tick) = 0;
  /// Waits up to `timeout` for a tick record (the simulated clock's lockstep).
  virtual bool wait_tick(std::chrono::milliseconds timeout) = 0;
  /// One line: middleware, topics' robot, domain.
  virtual std::string describe() const = 0;
  /// The finest stamp the robot's state carries [ns] (a G1's LowState counts milliseconds):
  /// the served robot stamps its states on this grid, so the core's answer names the stamp
  /// exactly.
  virtual std::uint64_t stamp_resolution_ns() const { return 1; }
  /// True when this robot's middleware has a camera topic here (publish_camera works).
  virtual bool has_camera() const { return false; }
  /// Publishes `png` as the robot's camera picture, stamped `stamp_ns`; false when it could
  /// not be written (or there is no camera topic).
  virtual bool publish_camera(const std::string& /*png*/, std::uint64_t /*stamp_ns*/) {
    return false;
  }
};

}  // namespace teleop::host_sim
