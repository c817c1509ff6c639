#pragma once
// The host_sim program as a function: parse, build the run, run it with a progress bar on a
// terminal, write the outputs, print the summary. main() only forwards to it, so tests can
// run the whole program in-process.

#include <iosfwd>
#include <string>
#include <vector>

namespace teleop::host_sim {

/// Exit codes: 0 success of the program (whether or not the scene succeeded), 1 an output
/// could not be written, 2 a bad argument or input file.
int run_app(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace teleop::host_sim
