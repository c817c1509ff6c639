#pragma once
// The counters every round-trip benchmark reports: the median, p99 and maximum of the
// measured round trips [us], and how many got no answer within the benchmark's bound.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace teleop::bench {

/// Sets p50_us, p99_us, max_us and unanswered on `state` from `us` (sorted here).
inline void report_round_trips(benchmark::State& state, std::vector<double> us,
                               std::uint64_t unanswered) {
  std::sort(us.begin(), us.end());
  const auto q = [&](double p) {
    return us.empty() ? 0.0 : us[static_cast<std::size_t>(p * static_cast<double>(us.size() - 1))];
  };
  state.counters["p50_us"] = q(0.50);
  state.counters["p99_us"] = q(0.99);
  state.counters["max_us"] = us.empty() ? 0.0 : us.back();
  state.counters["unanswered"] = static_cast<double>(unanswered);
}

}  // namespace teleop::bench
