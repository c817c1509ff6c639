#pragma once
// --robot sim: host_sim's robot and world (the Box2D plant, LiDAR, objects of a scene) in this
// process, stepped by the onboard loop's clock instead of by a scripted operator. The
// operator is whatever the link accepted last, so the run writes the same files as a host_sim
// run (log.csv, measures.json, the pictures) and is measured the same way.

#include <memory>
#include <string>

#include "firmware/control/control_params.hpp"
#include "hal/linux/onboard/robot_side.hpp"

namespace teleop::host_sim {
class Simulation;
class StageClock;
}  // namespace teleop::host_sim

namespace teleop::onboard {

struct SimRobotOptions {
  std::string scene;  ///< a host_sim scene name
  std::string profile = "tiago";
  control::ControlParams params{};
  std::string out_dir;           ///< where the outputs go (created)
  double seconds = 0.0;          ///< run length cap [s]; 0: the scene's own
  std::uint32_t seed = 1;        ///< the scene's placement jitter
  std::string op_label = "udp";  ///< the operator's name in measures.json
};

/// The simulated robot as the tests see it: a RobotSide with its simulation in view.
class SimRobotView : public RobotSide {
 public:
  /// The run: plant, objects, measures, the scene's success.
  virtual const host_sim::Simulation& simulation() const = 0;
  /// Where the log's stage times come from (not owned; the loop's clock and link).
  virtual void set_stage_clock(const host_sim::StageClock* clock) = 0;
};

/// Builds the simulated robot. On a problem (unknown scene or profile, output directory)
/// returns nullptr and sets `error` to one line.
std::unique_ptr<SimRobotView> make_sim_robot(const SimRobotOptions& options, std::string& error);

}  // namespace teleop::onboard
