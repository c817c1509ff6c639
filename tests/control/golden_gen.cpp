// Writes the golden traces, double and float, into a directory (run it only through
// tools/regen-golden).
#include <cstdio>
#include <string>

#include "tests/control/golden_scenario.hpp"

namespace {

template <class S>
int write_trace(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::perror(path.c_str());
    return 1;
  }
  std::fprintf(f, "%s\n", teleop::control::golden::header());
  teleop::control::golden::run<S>([f](const char* row) { std::fprintf(f, "%s\n", row); });
  return std::fclose(f) == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s GOLDEN_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int rc = write_trace<double>(dir + "/" + teleop::control::golden::kDoubleFile);
  return rc != 0 ? rc : write_trace<float>(dir + "/" + teleop::control::golden::kFloatFile);
}
