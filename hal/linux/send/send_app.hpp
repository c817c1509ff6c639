#pragma once
// tools/send (teleop_send) as a function: plays an operator CSV to the robot over the
// authenticated link. main() forwards to it; tests run it in-process.

#include <iosfwd>
#include <string>
#include <vector>

namespace teleop::send {

/// Exit codes: 0 played to the end; 1 the socket failed or the robot never answered;
/// 2 a bad argument, key or CSV.
int run_send(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace teleop::send
