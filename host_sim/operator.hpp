#pragma once
// An operator: whatever produces the VR rig's samples (io::OperatorInput, OpenXR stage
// frame) tick by tick. A scripted operator watches the robot as a person would (what the
// robot and objects do, and the GUI status frame) to decide its next input; a recorded one
// plays a CSV file back.

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "host_sim/objects.hpp"
#include "host_sim/robot_plant.hpp"

namespace teleop::host_sim {

/// What an operator can see at the start of a tick.
struct Observation {
  double t_s = 0.0;                            ///< simulated time [s]
  const RobotPlant* plant = nullptr;           ///< the robot, as seen through the headset
  const ObjectWorld* objects = nullptr;        ///< the objects
  const io::Status<double>* status = nullptr;  ///< last GUI frame (arm states, warnings)
};

class Operator {
 public:
  virtual ~Operator() = default;
  /// Writes this tick's sample into `in` (the operator keeps `sequence` increasing for
  /// each new sample, and repeats the previous sample between the rig's frames).
  virtual void sample(const Observation& obs, io::OperatorInput<double>& in) = 0;
  /// True when the operator has nothing more to do (its script ran to the end).
  virtual bool finished() const = 0;
};

}  // namespace teleop::host_sim
