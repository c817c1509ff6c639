// Per-tick cost of the measures and of the link's packets: active_flags, one accumulator
// add, encode and decode of both packets (double core).

#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "firmware/control/activity.hpp"
#include "firmware/measures/measures.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/status_packet.hpp"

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

void BM_EncodeOperatorInput(benchmark::State& st) {
  io::OperatorInput<double> in;
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  for (auto _ : st) {
    ++in.sequence;
    benchmark::DoNotOptimize(protocol::encode(in, std::span<std::uint8_t>(b)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeOperatorInput);

void BM_DecodeOperatorInput(benchmark::State& st) {
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  (void)protocol::encode(io::OperatorInput<double>{}, std::span<std::uint8_t>(b));
  for (auto _ : st) {
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(protocol::decode_operator_input<double>(b));
  }
}
BENCHMARK(BM_DecodeOperatorInput);

void BM_EncodeStatus(benchmark::State& st) {
  io::Status<double> s;
  s.minimap.count = io::kMiniMapPoints;
  std::array<std::uint8_t, protocol::kStatusBytes> b{};
  for (auto _ : st) {
    ++s.tick;
    benchmark::DoNotOptimize(protocol::encode(s, std::span<std::uint8_t>(b)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeStatus);

void BM_DecodeStatus(benchmark::State& st) {
  io::Status<double> s;
  s.minimap.count = io::kMiniMapPoints;
  std::array<std::uint8_t, protocol::kStatusBytes> b{};
  (void)protocol::encode(s, std::span<std::uint8_t>(b));
  for (auto _ : st) {
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(protocol::decode_status<double>(b));
  }
}
BENCHMARK(BM_DecodeStatus);

}  // namespace
}  // namespace teleop
