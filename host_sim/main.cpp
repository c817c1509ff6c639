// host_sim: the simulated home, the curriculum and the four tasks, run as a person would.
#include <iostream>
#include <string>
#include <vector>

#include "host_sim/app.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return teleop::host_sim::run_app(args, std::cout, std::cerr);
}
