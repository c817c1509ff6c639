// BM_Ik/tiago/<scalar>/{cold,warm}: the analytic TIAGo arm IK (right arm) on 10,000 random
// in-limit configurations. cold: FK targets of independent random configurations, seed =
// mid-range joints. warm: FK targets along a closed joint-space path through random in-limit
// waypoints (about 0.01-0.03 rad per joint per step), seed = the previous solution.
// Counters: solve_rate (position and orientation error both below 1e-5, as TRAC-IK's tests
// count), max_error_m (worst position error over all targets), and the per-solve latency
// percentiles p50_us, p90_us, p99_us, max_us from one timed pass over the targets.
// BM_IkWorstCase/tiago/double/unreachable: the same cold targets moved 1 m out of reach,
// where every stage of the bounded search runs (solve_rate is 0 by construction).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/tiago.hpp"

namespace {

using teleop::kinematics::IkResult;
using teleop::kinematics::TiagoArmIk;
namespace math = teleop::math;

constexpr int kTargets = 10000;
constexpr int kWarmStepsPerSegment = 100;
constexpr double kSolveTolerance = 1e-5;

template <class S>
struct Problem {
  std::vector<math::Pose<S>> targets;
  std::vector<std::array<S, 7>> truth;
};

template <class S>
std::array<S, 7> random_q(const TiagoArmIk<S>& ik, std::mt19937_64& rng) {
  std::array<S, 7> q{};
  for (std::size_t i = 0; i < 7; ++i) {
    std::uniform_real_distribution<double> u(math::to_double(ik.chain().lower(i)),
                                             math::to_double(ik.chain().upper(i)));
    q[i] = math::from_double<S>(u(rng));
  }
  return q;
}

enum class Kind { kCold, kWarm, kUnreachable };

template <class S>
Problem<S> make_problem(const TiagoArmIk<S>& ik, Kind kind) {
  const bool warm = kind == Kind::kWarm;
  Problem<S> p;
  std::mt19937_64 rng(20240611);
  if (!warm) {
    for (int n = 0; n < kTargets; ++n) {
      p.truth.push_back(random_q(ik, rng));
    }
  } else {
    const int segments = kTargets / kWarmStepsPerSegment;
    std::vector<std::array<S, 7>> way;
    for (int n = 0; n < segments; ++n) {
      way.push_back(random_q(ik, rng));
    }
    for (int n = 0; n < segments; ++n) {
      const auto& a = way[static_cast<std::size_t>(n)];
      const auto& b = way[static_cast<std::size_t>((n + 1) % segments)];  // closed path
      for (int k = 0; k < kWarmStepsPerSegment; ++k) {
        const S s = math::from_double<S>(static_cast<double>(k) / kWarmStepsPerSegment);
        std::array<S, 7> q{};
        for (std::size_t i = 0; i < 7; ++i) {
          q[i] = a[i] + s * (b[i] - a[i]);
        }
        p.truth.push_back(q);
      }
    }
  }
  for (const auto& q : p.truth) {
    p.targets.push_back(ik.chain().fk(q));
    if (kind == Kind::kUnreachable) {
      // 1 m further ahead: out of reach, so every solve runs the whole bounded search.
      p.targets.back().translation.x() += math::from_double<S>(1.0);
    }
  }
  return p;
}

template <class S>
void bm_ik(benchmark::State& state, Kind kind) {
  const bool warm = kind == Kind::kWarm;
  const TiagoArmIk<S> ik(teleop::robots::kTiagoSpec.arms[teleop::robots::kRight]);
  const Problem<S> p = make_problem(ik, kind);
  const std::array<S, 7> mid = ik.mid_range();

  // One timed pass: quality counters and per-solve latency percentiles.
  std::vector<double> us;
  us.reserve(p.targets.size());
  int solved = 0;
  double max_err = 0.0;
  std::array<S, 7> seed = warm ? p.truth.front() : mid;
  for (const auto& t : p.targets) {
    const auto t0 = std::chrono::steady_clock::now();
    const IkResult<S, 7> r = ik.solve(t, seed);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    S pe{};
    S oe{};
    teleop::kinematics::pose_error(ik.chain(), r.q, t, pe, oe);
    const double pos = math::to_double(pe);
    if (pos < kSolveTolerance && math::to_double(oe) < kSolveTolerance &&
        ik.chain().within_limits(r.q)) {
      ++solved;
    }
    max_err = std::max(max_err, pos);
    if (warm) {
      seed = r.q;
    }
  }
  std::sort(us.begin(), us.end());
  const auto pct = [&](double f) {
    return us[static_cast<std::size_t>(f * static_cast<double>(us.size() - 1))];
  };

  std::size_t i = 0;
  seed = warm ? p.truth.front() : mid;
  for (auto _ : state) {
    const IkResult<S, 7> r = ik.solve(p.targets[i], seed);
    benchmark::DoNotOptimize(r);
    if (warm) {
      seed = r.q;
    }
    if (++i == p.targets.size()) {
      i = 0;
      seed = warm ? p.truth.front() : mid;
    }
  }
  state.counters["solve_rate"] =
      static_cast<double>(solved) / static_cast<double>(p.targets.size());
  state.counters["max_error_m"] = max_err;
  state.counters["p50_us"] = pct(0.5);
  state.counters["p90_us"] = pct(0.9);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_Ik/tiago/double/cold", bm_ik<double>, Kind::kCold)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Ik/tiago/double/warm", bm_ik<double>, Kind::kWarm)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Ik/tiago/float/cold", bm_ik<float>, Kind::kCold)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Ik/tiago/float/warm", bm_ik<float>, Kind::kWarm)
      ->Unit(benchmark::kMicrosecond);
  // The bounded worst case: nothing feasible, so scan, refinement and DLS all run.
  benchmark::RegisterBenchmark("BM_IkWorstCase/tiago/double/unreachable", bm_ik<double>,
                               Kind::kUnreachable)
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
