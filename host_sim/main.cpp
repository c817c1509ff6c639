// host_sim: the simulated home, the curriculum and the four tasks, run as a person would.
#include <iostream>
#include <string>
#include <vector>

#include "host_sim/app.hpp"
#include "host_sim/render.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const int code = teleop::host_sim::run_app(args, std::cout, std::cerr);
  // The libraries' caches, freed so that a leak check at exit reports only our own leaks.
  teleop::host_sim::release_render_caches();
  return code;
}
