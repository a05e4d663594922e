// A study cell's costs on the 3-loop circle recording (seed 1, 27 925 frames): reading
// the file, the sensor front end for all 64 units (decode, calibrate, invert,
// health checks: what a study does once per recording), and one phase-1 cell
// replayed from that decoding (S2, core: mask, estimator, metrics, outputs).
// One core. Run:
//   build/bench/replay_bench --benchmark_min_time=1
// Figures: docs/performance.md.

#include <benchmark/benchmark.h>

#include <string>

#include "common/file_util.h"
#include "io/dataset_reader.h"
#include "replay/decoded_recording.h"
#include "replay/replay_run.h"
#include "simulator/simulation.h"
#include "simulator/simulation_dataset.h"

namespace {

// Simulated once per process, into the temporary folder.
const std::string& CircleRecording() {
  static const std::string path = [] {
    const std::string p = "/tmp/whiskerbench_bench_circle_3loops.mcap";
    wb::SimulationOptions options;
    options.seed = 1;
    options.track.name = "circle";
    options.track.loops = 3;
    wb::DatasetWriter writer(p, wb::MakeDatasetInfo(options, "whiskerbench bench"));
    wb::Simulate(options, [&](const wb::SimFrame& frame) { writer.Write(frame); });
    writer.Close();
    return p;
  }();
  return path;
}

const wb::WhiskerMask kAllUnits = wb::ParseWhiskerConfiguration("S1");

void BM_ReadRecording(benchmark::State& state) {
  const wb::DatasetReader reader(CircleRecording());
  uint64_t frames = 0;
  for (auto _ : state) frames += reader.ForEachFrame([](const wb::SimFrame& f) { benchmark::DoNotOptimize(f); });
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadRecording)->Unit(benchmark::kSecond)->UseRealTime();

void BM_FrontEndAllUnits(benchmark::State& state) {
  const std::string sha256 = wb::Sha256OfFile(CircleRecording());
  uint64_t frames = 0;
  for (auto _ : state) {
    const wb::DecodedRecording decoded = wb::DecodeRecording(CircleRecording(), sha256, kAllUnits, wb::ReplayOptions{});
    frames += decoded.frames.size();
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrontEndAllUnits)->Unit(benchmark::kSecond)->UseRealTime();

void BM_PhaseOneCellFromDecoded(benchmark::State& state) {
  const wb::DecodedRecording decoded =
      wb::DecodeRecording(CircleRecording(), wb::Sha256OfFile(CircleRecording()), kAllUnits, wb::ReplayOptions{});
  wb::ReplayOptions options;
  options.configuration = "S2";
  options.estimator = "core";
  double estimator_s = 0.0;
  for (auto _ : state) estimator_s += wb::RunReplay(decoded, options, "/tmp/whiskerbench_bench_cell").estimator_seconds;
  state.counters["estimator_s"] = benchmark::Counter(estimator_s, benchmark::Counter::kAvgIterations);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(decoded.frames.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhaseOneCellFromDecoded)->Unit(benchmark::kSecond)->UseRealTime();

void BM_PhaseOneCellFromFile(benchmark::State& state) {
  wb::ReplayOptions options;
  options.configuration = "S2";
  options.estimator = "core";
  double estimator_s = 0.0;
  for (auto _ : state) {
    estimator_s += wb::RunReplay(CircleRecording(), options, "/tmp/whiskerbench_bench_cell_file").estimator_seconds;
  }
  state.counters["estimator_s"] = benchmark::Counter(estimator_s, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PhaseOneCellFromFile)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
