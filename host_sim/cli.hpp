#pragma once
// The host_sim command line: parsing and validation, kept apart from running so that every
// bad-argument path can be tested without starting a simulation.

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/control/control_params.hpp"
#include "hal/dds/middleware_settings.hpp"

namespace teleop::host_sim {

struct CliOptions {
  bool help = false;
  bool list = false;
  std::string scene;              ///< empty: the default scene
  std::string op = "sequential";  ///< scripted operator name, or a .csv file
  std::string profile = "tiago";
  std::string out_dir = "host_sim_out";
  double seconds = 0.0;  ///< 0: the scene's own cap [s]
  std::uint32_t seed = 1;
  bool list_params = false;             ///< print the parameter table for the profile
  bool list_params_markdown = false;    ///< print the table of docs/control-loop.md
  std::string params_file;              ///< --params FILE (empty: none)
  std::vector<std::string> param_sets;  ///< --param NAME=VALUE, in order (after the file)
  std::string serve;                    ///< --serve ros2|unitree: the robot on DDS, no core
  std::uint32_t domain_id = 0;          ///< --domain: the DDS domain for --serve
  std::string dds_mode = "default";     ///< --dds default|loopback|INTERFACE
  bool lockstep = false;                ///< --clock sim (for --serve)
  double idle_timeout_s = 10.0;         ///< --idle-timeout [s] (for --serve --clock sim)
  double camera_hz = 0.0;  ///< --camera HZ: --serve ros2 publishes the top-down view (0: off)
  /// --participant N: a person drawn from the population drives the scripted plan
  /// (operator_population.hpp); -1: the fixed operator named by --operator.
  std::int64_t participant = -1;
  bool video = false;  ///< --video: also write run.mp4 (top-down view and GUI side by side)
  int video_fps = 25;  ///< --video-fps N: its frames per simulated second, 1..60
};

struct CliParse {
  CliOptions options;
  std::string error;  ///< empty when the arguments are valid; else one line for the user
  bool ok() const noexcept { return error.empty(); }
};

/// Parses `args` (without the program name). Unknown flags, missing or malformed values,
/// unknown scenes, operators and profiles are errors. A .csv operator is only checked for
/// its name here; its content is checked when it is loaded.
CliParse parse_cli(const std::vector<std::string>& args);

/// The parameters a run uses: the profile's defaults, then the --params file, then each
/// --param in order. On a problem `error` is one line naming the parameter (and its range)
/// and the result is not to be used.
struct ParamsLoad {
  control::ControlParams params{};
  /// The middleware's lines of the file and of --param (dds::is_middleware_setting), in
  /// order, for the robot binding to check.
  dds::Settings middleware;
  std::string error;
  bool ok() const noexcept { return error.empty(); }
};
ParamsLoad load_params(const CliOptions& options);

/// The --list-params text: every parameter with its type, unit, range, the value in
/// `params` and its reason.
std::string list_params_text(const control::ControlParams& params);

/// Every parameter with each profile's default, as the Markdown table of
/// docs/control-loop.md (a test keeps the two equal).
std::string params_markdown();

/// The --help text.
std::string usage();

/// True when `op` names a CSV file rather than a scripted operator.
bool is_csv_operator(const std::string& op);

}  // namespace teleop::host_sim
