#pragma once
// The host_sim command line: parsing and validation, kept apart from running so that every
// bad-argument path can be tested without starting a simulation.

#include <cstdint>
#include <string>
#include <vector>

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

/// The --help text.
std::string usage();

/// True when `op` names a CSV file rather than a scripted operator.
bool is_csv_operator(const std::string& op);

}  // namespace teleop::host_sim
