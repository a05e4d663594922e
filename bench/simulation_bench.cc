// Simulated seconds per wall second: the 3-loop circle with all 64 whiskers,
// one core (the simulation is single-threaded). Run:
//   build/bench/simulation_bench --benchmark_min_time=0.1
// Figures: docs/performance.md.

#include <benchmark/benchmark.h>

#include "simulator/simulation.h"

namespace {

void BM_SimulateCircleThreeLoops(benchmark::State& state) {
  wb::SimulationOptions options;
  options.track.name = "circle";
  options.track.loops = 3;
  double simulated_s = 0.0;
  for (auto _ : state) {
    int64_t frames = 0;
    const wb::SimulationStats stats = wb::Simulate(options, [&](const wb::SimFrame&) { ++frames; });
    benchmark::DoNotOptimize(frames);
    simulated_s += stats.simulated_s;
  }
  // "sim_s_per_wall_s": simulated seconds per wall-clock second (x real time).
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateCircleThreeLoops)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
