// key_file_check FILE: loads FILE with load_key_file and prints its one-line message; exit 0
// only when the key is accepted. Lets the keygen test check tools/keygen's output with the
// loader the robot runs.

#include <cstdio>

#include "hal/linux/key_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: key_file_check FILE\n", stderr);
    return 2;
  }
  const teleop::hal::KeyFileResult r = teleop::hal::load_key_file(argv[1]);
  if (r.status == teleop::hal::KeyFileStatus::kBadFormat) {
    std::printf("%s (%s)\n", to_message(r.status), to_message(r.format));
  } else {
    std::printf("%s\n", to_message(r.status));
  }
  return r.ok() ? 0 : 1;
}
