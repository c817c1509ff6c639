// teleop_send (tools/send): an operator CSV played to teleop_onboard over the real link.
#include <iostream>
#include <string>
#include <vector>

#include "hal/linux/send/send_app.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return teleop::send::run_send(args, std::cout, std::cerr);
}
