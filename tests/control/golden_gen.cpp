// Writes the golden trace (run it only through tools/regen-golden).
#include <cstdio>

#include "tests/control/golden_scenario.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.csv\n", argv[0]);
    return 2;
  }
  std::FILE* f = std::fopen(argv[1], "w");
  if (f == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  std::fprintf(f, "%s\n", teleop::control::golden::header());
  teleop::control::golden::run([f](const char* row) { std::fprintf(f, "%s\n", row); });
  return std::fclose(f) == 0 ? 0 : 1;
}
