#pragma once
// host_sim --serve ros2|unitree: the scene's world with the simulated robot obeying the
// commands on its middleware and publishing its state there, with no core inside. The core's
// tick records arrive on the study topic and are measured as in any run, so measures.json,
// log.csv and topdown.png are written as usual.
//
// Clocks: wall steps the world at the core's period in real time, applying the newest
// commands (a robot does this). Sim is lockstep: each tick publishes the state and waits for
// the core's answer to exactly that state (its tick record names the state's stamp), so a run
// through the middleware sees the same sequence of states and commands as an in-process run.

#include <ostream>
#include <string>

#include "firmware/control/control_params.hpp"
#include "hal/dds/bus_config.hpp"

namespace teleop::host_sim {

struct ServeOptions {
  std::string robot;  ///< "ros2" or "unitree"
  std::string scene;  ///< the scene name (empty: default)
  std::string profile = "tiago";
  control::ControlParams params{};
  dds::BusConfig bus;
  std::string out_dir = "host_sim_out";
  double seconds = 0.0;  ///< run length cap [s]; 0: the scene's
  std::uint32_t seed = 1;
  bool lockstep = false;         ///< --clock sim
  double idle_timeout_s = 10.0;  ///< sim clock: end when no core answer for this long [s]
  double camera_hz = 0.0;        ///< the top-down view as the camera, per simulated second (0: off)
};

/// Runs the served robot until the time cap, a signal (SIGINT/SIGTERM) or, on the sim clock,
/// the idle timeout; writes the outputs. Exit code 0, 1 (an output or the middleware failed),
/// 2 (a bad setting).
int run_serve(const ServeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace teleop::host_sim
