// seed_verdicts CORPUS_DIR: replays each committed packet seed through a fresh receiver, the
// way its fuzz target drives one (ticks, tag budget, nonce rotation), and compares the
// verdicts with the scenario the seed was written for (docs/testing.md, "Seeds"). A change to
// the protocol that turns a seed into a different scenario fails here, rather than silently
// leaving the fuzzer to start from inputs that no longer reach the checks they were for.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "tests/fuzz/datagram_stream.hpp"
#include "tests/fuzz/fuzz_link.hpp"

namespace {

namespace p = teleop::protocol;
namespace f = teleop::fuzz;
namespace io = teleop::io;
using Auth = teleop::hal::SodiumHmac128;

struct Expected {
  const char* target;
  const char* seed;
  const char* verdicts;  ///< space-separated; "rotate" where the target rotates the nonce
};

constexpr Expected kExpected[] = {
    {"fuzz_operator_packet", "one.bin", "accepted"},
    {"fuzz_operator_packet", "window.bin", "accepted accepted accepted late replayed accepted"},
    {"fuzz_operator_packet", "restart.bin", "unbound accepted accepted old_session accepted"},
    {"fuzz_operator_packet", "stale.bin", "accepted stale accepted"},
    {"fuzz_operator_packet", "flood.bin",
     "bad_magic too_short bad_length bad_version bad_tag bad_tag bad_tag bad_tag rate_limited "
     "accepted"},
    {"fuzz_operator_packet", "rotation.bin",
     "accepted accepted accepted accepted accepted accepted accepted accepted accepted rotate "
     "accepted"},
    {"fuzz_operator_packet", "table_full.bin",
     "accepted accepted accepted accepted accepted accepted accepted accepted accepted "
     "session_table_full rotate"},
    {"fuzz_status_packet", "one.bin", "rebound"},
    {"fuzz_status_packet", "window.bin", "rebound accepted accepted late replayed accepted"},
    {"fuzz_status_packet", "restart.bin",
     "wrong_peer rebound rebound old_session old_session accepted bad_tag"},
    {"fuzz_status_packet", "stale.bin", "rebound stale"},
    {"fuzz_status_packet", "session_zero_first.bin", "old_session rebound"},
    {"fuzz_status_packet", "negative_zero_unused_point.bin", "bad_value"},
};

std::string guard_verdicts(std::span<const std::uint8_t> input) {
  const f::Records records = f::parse_records(input);
  p::GuardConfig cfg;
  cfg.max_tag_checks_per_tick = f::kTagChecksPerTick;
  p::OperatorLinkGuard<double, Auth> guard(f::fuzz_auth(), f::kRobotNonce, cfg);
  std::string out;
  std::uint64_t tick = 0;
  for (std::size_t i = 0; i < records.count; ++i) {
    const f::Record& r = records.at[i];
    if (i == 0 || r.rx_ns / f::kTickNs != tick) {
      tick = r.rx_ns / f::kTickNs;
      guard.begin_tick();
    }
    io::OperatorInput<double> in;
    out.append(out.empty() ? "" : " ")
        .append(p::to_string(guard.check(input.subspan(r.offset, r.size), r.rx_ns, in)));
    if (guard.nonce_rotation_due() && !r.hold) {
      guard.rotate_nonce(f::next_nonce(guard.nonce()));
      out.append(" rotate");
    }
  }
  return out;
}

std::string sender_verdicts(std::span<const std::uint8_t> input) {
  const f::Records records = f::parse_records(input);
  p::OperatorSender<double, Auth> sender(f::fuzz_auth(), f::kOperatorSession);
  std::string out;
  for (std::size_t i = 0; i < records.count; ++i) {
    const f::Record& r = records.at[i];
    io::Status<double> s;
    out.append(out.empty() ? "" : " ")
        .append(p::to_string(sender.accept_status(input.subspan(r.offset, r.size), r.rx_ns, s)));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: seed_verdicts CORPUS_DIR\n", stderr);
    return 2;
  }
  int failed = 0;
  for (const Expected& e : kExpected) {
    const std::filesystem::path path = std::filesystem::path(argv[1]) / e.target / e.seed;
    std::ifstream file(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), {});
    const std::string got = std::string(e.target) == "fuzz_status_packet" ? sender_verdicts(bytes)
                                                                          : guard_verdicts(bytes);
    if (!file || got != e.verdicts) {
      std::fprintf(stderr, "seed_verdicts: %s\n  want: %s\n  got:  %s\n", path.c_str(), e.verdicts,
                   file ? got.c_str() : "(cannot read)");
      ++failed;
    }
  }
  std::printf("seed_verdicts: %zu seeds, %d differ\n", std::size(kExpected), failed);
  return failed == 0 ? 0 : 1;
}
