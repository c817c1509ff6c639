// Per-tick cost of the measures and of the link's packets: active_flags, one accumulator
// add, and the authenticated packets of both directions (encode, the robot's guard, the
// operator's status checks; double core, libsodium HMAC).

#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "firmware/control/activity.hpp"
#include "firmware/measures/measures.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop {
namespace {

void BM_ActiveFlags(benchmark::State& st) {
  const auto t = control::make_activity_thresholds(control::ActivityParams<double>{}, 0.002);
  io::Command<double> prev;
  io::Command<double> cur;
  cur.arm_q_rad[1][6] = 1e-5;  // below threshold: every joint is compared
  std::array<bool, 2> engaged{true, true};
  for (auto _ : st) {
    benchmark::DoNotOptimize(control::active_flags(prev, cur, engaged, 0.0, t));
    benchmark::DoNotOptimize(cur);
  }
}
BENCHMARK(BM_ActiveFlags);

void BM_MeasuresAdd(benchmark::State& st) {
  measures::MeasuresAccumulator<double> acc(0.002);
  io::TickRecord<double> r;
  r.hand_speed_mps = {0.1, 0.2};
  r.min_obstacle_m = 0.5;
  std::uint32_t i = 0;
  for (auto _ : st) {
    r.active = i++ & 0x1FU;
    acc.add(r);
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_MeasuresAdd);

const hal::SodiumHmac128& bench_auth() {
  static const std::array<std::uint8_t, 32> key{};
  static const hal::SodiumHmac128 a{std::span<const std::uint8_t, 32>(key)};
  return a;
}
constexpr std::uint64_t kNonce = 0x1234ULL;
constexpr std::uint64_t kSession = 0x5678ULL;

void BM_EncodeOperatorInput(benchmark::State& st) {
  protocol::OperatorSender<double, hal::SodiumHmac128> sender(bench_auth(), kSession);
  io::OperatorInput<double> in;
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  std::uint64_t now = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(sender.encode(in, now += 2'000'000, std::span<std::uint8_t>(b)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeOperatorInput);

// Encode and the guard's full accept path (frame, tag, window, freshness, values).
void BM_OperatorInputEncodeAndGuard(benchmark::State& st) {
  protocol::OperatorLinkGuard<double, hal::SodiumHmac128> guard(bench_auth(), kNonce,
                                                                protocol::GuardConfig{});
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  io::OperatorInput<double> in;
  io::OperatorInput<double> out;
  std::uint64_t counter = 0;
  for (auto _ : st) {
    ++counter;
    const protocol::Header h{0, kSession, counter, counter * 2'000'000, kNonce};
    (void)protocol::encode_operator_input(in, h, bench_auth(), std::span<std::uint8_t>(b));
    guard.begin_tick();
    benchmark::DoNotOptimize(guard.check(b, counter * 2'000'000, out));
  }
}
BENCHMARK(BM_OperatorInputEncodeAndGuard);

// A forged packet: what each datagram of a flood costs the robot (one HMAC).
void BM_GuardRejectForged(benchmark::State& st) {
  protocol::OperatorLinkGuard<double, hal::SodiumHmac128> guard(bench_auth(), kNonce,
                                                                protocol::GuardConfig{});
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  (void)protocol::encode_operator_input(io::OperatorInput<double>{},
                                        protocol::Header{0, kSession, 1, 0, kNonce}, bench_auth(),
                                        std::span<std::uint8_t>(b));
  b[protocol::kOperatorInputBytes - 1] ^= 1U;
  io::OperatorInput<double> out;
  for (auto _ : st) {
    guard.begin_tick();
    benchmark::DoNotOptimize(guard.check(b, 0, out));
  }
}
BENCHMARK(BM_GuardRejectForged);

void BM_EncodeStatus(benchmark::State& st) {
  io::Status<double> s;
  s.minimap.count = io::kMiniMapPoints;
  std::array<std::uint8_t, protocol::kStatusBytes> b{};
  std::uint64_t counter = 0;
  for (auto _ : st) {
    ++s.tick;
    const protocol::Header h{0, kNonce, ++counter, counter * 2'000'000, kSession};
    benchmark::DoNotOptimize(
        protocol::encode_status(s, h, bench_auth(), std::span<std::uint8_t>(b)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeStatus);

// Encode a status and the operator's full accept path on it.
void BM_StatusEncodeAndAccept(benchmark::State& st) {
  protocol::OperatorSender<double, hal::SodiumHmac128> sender(bench_auth(), kSession);
  io::Status<double> s;
  s.minimap.count = io::kMiniMapPoints;
  io::Status<double> out;
  std::array<std::uint8_t, protocol::kStatusBytes> b{};
  std::uint64_t counter = 0;
  for (auto _ : st) {
    ++counter;
    const protocol::Header h{0, kNonce, counter, counter * 2'000'000, kSession};
    (void)protocol::encode_status(s, h, bench_auth(), std::span<std::uint8_t>(b));
    benchmark::DoNotOptimize(sender.accept_status(b, counter * 2'000'000, out));
  }
}
BENCHMARK(BM_StatusEncodeAndAccept);

}  // namespace
}  // namespace teleop
