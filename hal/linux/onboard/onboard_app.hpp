#pragma once
// The teleop_onboard program as a function (main() forwards to it), so that tests run it
// in-process as well as as a child process.

#include <iosfwd>
#include <string>
#include <vector>

namespace teleop::onboard {

/// Exit codes: 0 the run ended (time cap, signal, or the sim clock's sender went silent);
/// 1 the socket or an output failed; 2 a bad argument, key, parameter file or scene.
int run_onboard(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace teleop::onboard
