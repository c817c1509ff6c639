// BM_Ik/<srs|g1>/<double|float>/<cold|warm>: our solvers on the shared target sets.
// Counters: solve_rate (both errors <= 1e-5, evaluated in double on the exact chain),
// max_error_m, median_us (per-solve wall time, steady_clock around each solve).

#include <benchmark/benchmark.h>

#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "tests/bench/kinematics/bench_targets.hpp"

namespace teleop::bench {
namespace {

template <class S, class From, std::size_t N>
std::array<S, N> cast(const std::array<From, N>& q) {
  std::array<S, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = static_cast<S>(q[i]);
  }
  return out;
}

template <class S, template <class> class Ik>
void run(benchmark::State& state, const robots::ArmSpec& arm, bool warm) {
  const TargetSet t = make_targets(arm, warm, warm ? 202 : 101);
  const Ik<S> ik(arm);
  const kinematics::ChainKinematics<double, 7> exact(arm);
  std::vector<math::Pose<S>> targets;
  for (const auto& p : t.pose) {
    targets.push_back(
        math::Pose<S>{p.rotation.template cast<S>(), p.translation.template cast<S>()});
  }
  Tally tally;
  tally.times_us.reserve(kTargets);
  std::array<S, 7> q_prev = cast<S>(warm ? t.q[0] : t.cold_seed);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::array<S, 7> seed = warm ? q_prev : cast<S>(t.cold_seed);
    const Clock::time_point a = Clock::now();
    const kinematics::IkResult<S, 7> r = ik.solve(targets[k], seed);
    const Clock::time_point b = Clock::now();
    benchmark::DoNotOptimize(r);
    tally.times_us.push_back(micros(a, b));
    const math::Pose<double> x = exact.fk(cast<double>(r.q));
    tally.add((x.translation - t.pose[k].translation).norm(),
              math::rotation_angle_between(x.rotation, t.pose[k].rotation));
    q_prev = r.q;
    k = (k + 1) % t.pose.size();
  }
  state.counters["solve_rate"] = static_cast<double>(tally.solved) / tally.solves;
  state.counters["max_error_m"] = tally.max_error_m;
  state.counters["median_us"] = tally.median_us();
}

void srs_double_cold(benchmark::State& s) {
  run<double, kinematics::SrsArmIk>(s, robots::kSrsSpec.arms[robots::kRight], false);
}
void srs_double_warm(benchmark::State& s) {
  run<double, kinematics::SrsArmIk>(s, robots::kSrsSpec.arms[robots::kRight], true);
}
void srs_float_cold(benchmark::State& s) {
  run<float, kinematics::SrsArmIk>(s, robots::kSrsSpec.arms[robots::kRight], false);
}
void srs_float_warm(benchmark::State& s) {
  run<float, kinematics::SrsArmIk>(s, robots::kSrsSpec.arms[robots::kRight], true);
}
void g1_double_cold(benchmark::State& s) {
  run<double, kinematics::G1ArmIk>(s, robots::kG1Spec.arms[robots::kRight], false);
}
void g1_double_warm(benchmark::State& s) {
  run<double, kinematics::G1ArmIk>(s, robots::kG1Spec.arms[robots::kRight], true);
}
void g1_float_cold(benchmark::State& s) {
  run<float, kinematics::G1ArmIk>(s, robots::kG1Spec.arms[robots::kRight], false);
}
void g1_float_warm(benchmark::State& s) {
  run<float, kinematics::G1ArmIk>(s, robots::kG1Spec.arms[robots::kRight], true);
}

// Exactly one pass over the 10,000 targets per run, so the counters describe all of them.
BENCHMARK(srs_double_cold)
    ->Name("BM_Ik/srs/double/cold")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(srs_double_warm)
    ->Name("BM_Ik/srs/double/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(srs_float_cold)
    ->Name("BM_Ik/srs/float/cold")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(srs_float_warm)
    ->Name("BM_Ik/srs/float/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_double_cold)
    ->Name("BM_Ik/g1/double/cold")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_double_warm)
    ->Name("BM_Ik/g1/double/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_float_cold)
    ->Name("BM_Ik/g1/float/cold")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_float_warm)
    ->Name("BM_Ik/g1/float/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace teleop::bench
