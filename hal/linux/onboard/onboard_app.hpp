#pragma once
// The teleop_onboard program as a function (main() forwards to it), so that tests run it
// in-process as well as as a child process.

#include <iosfwd>
#include <string>
#include <vector>

#include "hal/linux/key_file.hpp"

namespace teleop::onboard {

/// Exit codes: 0 the run ended (time cap, signal, or the sim clock's sender went silent);
/// 1 the socket or an output failed; 2 a bad argument, key, parameter file or scene.
/// One line saying what is wrong with a key file that did not load (for both programs).
std::string key_problem(const hal::KeyFileResult& key);

int run_onboard(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace teleop::onboard
