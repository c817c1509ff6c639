// The robot side's cost per datagram of each kind a flood can send, through
// OperatorLinkGuard::check (double core, libsodium HMAC-SHA-256/128), and the worst tick a
// flood can cause: what bounds the receive work of a tick (docs/benchmarks.md, "Link guard").
//   garbage       bad magic: the frame check only
//   rate_limited  a valid header once this tick's tag budget is spent: frame check only
//   forged        a valid header and a wrong tag: one tag check
//   replay        an authentic packet accepted before: tag check and the replay window
//   accepted      a new authentic packet: every check, the payload decoded
// BM_LinkGuardFloodTick: max_datagrams_per_poll (256) forgeries in one tick under the
// default budget: 64 tag checks, the rest rate-limited.

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop {
namespace {

using Auth = hal::SodiumHmac128;
using Guard = protocol::OperatorLinkGuard<double, Auth>;
using Packet = std::array<std::uint8_t, protocol::kOperatorInputBytes>;

constexpr std::uint64_t kNonce = 0x1234ULL;
constexpr std::uint64_t kSession = 0x5678ULL;
constexpr std::uint64_t kPeriodNs = 2'000'000;  // one packet a 500 Hz tick
/// Datagrams a OperatorLink poll reads at most: the link's default.
constexpr std::size_t kDatagramsPerPoll = hal::LinkConfig{}.max_datagrams_per_poll;

const Auth& bench_auth() {
  static const std::array<std::uint8_t, 32> key{};
  static const Auth a{std::span<const std::uint8_t, 32>(key)};
  return a;
}

/// The authentic packet number `counter`, sent and received at counter * kPeriodNs.
Packet packet(std::uint64_t counter) {
  Packet b{};
  const protocol::Header h{0, kSession, counter, counter * kPeriodNs, kNonce};
  (void)protocol::encode_operator_input(io::OperatorInput<double>{}, h, bench_auth(),
                                        std::span<std::uint8_t>(b));
  return b;
}

enum class Kind { kGarbage, kRateLimited, kForged, kReplay, kAccepted };

protocol::Verdict expected(Kind k) {
  switch (k) {
    case Kind::kGarbage:
      return protocol::Verdict::kBadMagic;
    case Kind::kRateLimited:
      return protocol::Verdict::kRateLimited;
    case Kind::kForged:
      return protocol::Verdict::kBadTag;
    case Kind::kReplay:
      return protocol::Verdict::kReplayed;
    case Kind::kAccepted:
      break;
  }
  return protocol::Verdict::kAccepted;
}

// Every kind but kAccepted feeds one datagram over and over; each iteration starts a tick,
// so the budget never interferes except where it is the point (rate_limited: budget 0).
void BM_LinkGuard(benchmark::State& st, Kind kind) {
  protocol::GuardConfig cfg;
  if (kind == Kind::kRateLimited) {
    cfg.max_tag_checks_per_tick = 0;
  }
  Guard guard(bench_auth(), kNonce, cfg);
  io::OperatorInput<double> out;
  Packet one = packet(1);
  if (kind == Kind::kGarbage) {
    one.fill(0x47);
  } else if (kind == Kind::kForged) {
    one[protocol::kOperatorInputBytes - 1] ^= 1U;
  } else if (kind == Kind::kReplay) {
    (void)guard.check(one, kPeriodNs, out);
  }
  if (kind != Kind::kAccepted) {
    if (guard.check(one, kPeriodNs, out) != expected(kind)) {
      st.SkipWithError("the datagram does not get the verdict this benchmark is about");
      return;
    }
    for (auto _ : st) {
      guard.begin_tick();
      benchmark::DoNotOptimize(guard.check(one, kPeriodNs, out));
    }
  } else {
    // Each accepted packet must be newer: encoded in batches outside the timed region.
    std::vector<Packet> batch(1024);
    std::uint64_t counter = 0;
    std::size_t next = batch.size();
    for (auto _ : st) {
      if (next == batch.size()) {
        st.PauseTiming();
        for (Packet& b : batch) {
          b = packet(++counter);
        }
        next = 0;
        st.ResumeTiming();
      }
      guard.begin_tick();
      const std::uint64_t rx_ns = (counter - batch.size() + next + 1) * kPeriodNs;
      if (guard.check(batch[next++], rx_ns, out) != protocol::Verdict::kAccepted) {
        st.SkipWithError("an authentic, newer packet was not accepted");
        return;
      }
    }
  }
  st.SetLabel(protocol::to_string(expected(kind)));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}
BENCHMARK_CAPTURE(BM_LinkGuard, garbage, Kind::kGarbage)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_LinkGuard, rate_limited, Kind::kRateLimited)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_LinkGuard, forged, Kind::kForged)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_LinkGuard, replay, Kind::kReplay)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_LinkGuard, accepted, Kind::kAccepted)->Unit(benchmark::kNanosecond);

// One tick of a flood at the poll's limit: the worst receive work of a tick, guard only.
void BM_LinkGuardFloodTick(benchmark::State& st) {
  Guard guard(bench_auth(), kNonce, protocol::GuardConfig{});
  Packet forged = packet(1);
  forged[protocol::kOperatorInputBytes - 1] ^= 1U;
  io::OperatorInput<double> out;
  for (auto _ : st) {
    guard.begin_tick();
    for (std::size_t i = 0; i < kDatagramsPerPoll; ++i) {
      benchmark::DoNotOptimize(guard.check(forged, kPeriodNs, out));
    }
  }
  const protocol::GuardCounters& c = guard.counters();
  const auto fed = static_cast<std::uint64_t>(st.iterations()) * kDatagramsPerPoll;
  if (c.accepted != 0 || std::uint64_t{c.bad_tag} + c.rate_limited != fed) {
    st.SkipWithError("a forgery got another verdict than bad_tag or rate_limited");
  }
  st.counters["tag_checks"] =
      benchmark::Counter(static_cast<double>(c.bad_tag) / static_cast<double>(st.iterations()));
}
BENCHMARK(BM_LinkGuardFloodTick)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace teleop
