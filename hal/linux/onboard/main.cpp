// teleop_onboard: the control core on the robot's computer, behind the authenticated link.
#include <iostream>
#include <string>
#include <vector>

#include "hal/linux/onboard/onboard_app.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return teleop::onboard::run_onboard(args, std::cout, std::cerr);
}
