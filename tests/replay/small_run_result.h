#pragma once

// A small RunResult with a value in every field, for the tests of its JSON
// and of the run outputs.

#include "replay/run_result.h"

namespace wb::testing {

inline ErrorStatistics Stats(double scale) {
  ErrorStatistics s;
  s.rmse_m = 1.0 * scale;
  s.mean_m = 0.5 * scale;
  s.median_m = 0.25 * scale;
  s.std_m = 0.125 * scale;
  s.min_m = 0.0;
  s.max_m = 2.0 * scale;
  s.sse_m2 = 9.0;  // not in result.json
  s.count = 4;
  return s;
}

inline LoopErrors Loop(double rmse_m, double centralized_rmse_m) {
  LoopErrors e;
  e.end_stamp_s = 3.0;
  e.up_to_loop_end = {rmse_m, centralized_rmse_m, 300};
  e.loop_only = {rmse_m, centralized_rmse_m, 300};
  return e;
}

// Every field set, one loop, one closure, two injected faults.
inline RunResult SmallRun() {
  RunResult r;
  r.whiskerbench_version = "0.1.0";
  r.dataset = {"d.mcap", "abc", 7, "circle", 2, "whiskerbench 0.1.0", 100.0};
  r.configuration = "S2";
  r.enabled_whiskers = 24;
  r.estimator = "core";
  r.estimator_parameters = {{"place_threshold", 1.0}};
  r.estimator_overrides = {{"place_threshold", 1.0}};
  r.build_id = "build";
  r.parameters = {0.01, 10, 5.0};
  r.frames = 300;
  r.per_loop = {{Loop(0.2, 0.1), Loop(0.05, 0.04), 75.0}};
  r.ape = {Stats(1.0), Stats(2.0), Stats(0.5)};
  r.rpe = {Stats(1.0), Stats(2.0)};
  r.loop_closures.accepted = 1;
  r.loop_closures.rejected = 2;
  r.loop_closures.false_accepted = 1;
  r.loop_closures.beyond_strict = 1;
  r.loop_closures.each = {{1.5, 2.5, 0.3, 1.0, true}};
  r.loop_closures.errors = {0.3, 0.3, 0.3, 1.0, 1.0, 1.0};
  r.loop_closures.false_beyond_translation_m = 0.2;
  r.loop_closures.false_beyond_rotation_deg = 5.0;
  r.loop_closures.strict_beyond_translation_m = 0.05;
  r.loop_closures.strict_beyond_rotation_deg = 1.0;
  r.estimator_statistics = {{"nodes", 12}};
  r.sensor_faults.injected = {{SensorFaultKind::kFrozen, 3, 5.0}, {SensorFaultKind::kArrayLost, 5, 10.0}};
  r.sensor_faults.dropped_frame_fraction = 0.05;
  r.sensor_faults.dropped_frames = 4;
  r.sensor_faults.detection = true;
  r.sensor_faults.per_whisker = {{3, {{"frozen", 5'020'000'000}}, 250}};
  r.sensor_faults.excluded_readings = 250;
  r.tip_error = Stats(0.001);
  r.map_points = 42;
  return r;
}

}  // namespace wb::testing
