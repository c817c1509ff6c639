// Simulated seconds per wall second: the default scene, headless, with its scripted
// operator, the control core at 500 Hz and the tick log written to a file (as host_sim does
// with no arguments, minus the pictures). Target: at least 200x real time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "host_sim/simulation.hpp"

namespace teleop::host_sim {
namespace {

void run_scene(benchmark::State& state, const std::string& name, Strategy strategy, bool log) {
  const Scene& scene = *find_scene(name);
  const std::string path = "/tmp/bench_host_sim_log.csv";
  double simulated_s = 0.0;
  for (auto _ : state) {
    Simulation sim(scene, make_core_controller("tiago", scene.time_limit_s),
                   std::make_unique<ScriptedOperator>(scene.plan(), strategy, 1), RunOptions{});
    TickLog tick_log(path);
    if (log) {
      sim.set_log(&tick_log);
    }
    sim.run();
    simulated_s += sim.t_s();
    benchmark::DoNotOptimize(sim.success());
  }
  std::remove(path.c_str());
  // Reported as a rate: simulated seconds per wall second, i.e. "x real time".
  state.counters["x_real_time"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

void BM_DefaultScene_Logging(benchmark::State& state) {
  run_scene(state, default_scene_name(), Strategy::kSequential, true);
}
BENCHMARK(BM_DefaultScene_Logging)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_DefaultScene_NoLog(benchmark::State& state) {
  run_scene(state, default_scene_name(), Strategy::kSequential, false);
}
BENCHMARK(BM_DefaultScene_NoLog)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace teleop::host_sim
