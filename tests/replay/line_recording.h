#pragma once

// The first seconds of the line track (seed 7), recorded once per test
// program into its temporary folder: the replay tests' real dataset.

#include <gtest/gtest.h>

#include <string>

#include "simulator/simulation.h"
#include "simulator/simulation_dataset.h"

namespace wb {

// Writes `name` in the test temporary folder and returns its path; `stats`
// (optional) gets the simulator's own measurement of the run.
inline std::string RecordLineTrack(const std::string& name, double duration_s, SimulationStats* stats = nullptr) {
  const std::string path = ::testing::TempDir() + "/" + name;
  SimulationOptions options;
  options.track.name = "line";
  options.max_duration_s = duration_s;
  DatasetWriter writer(path, MakeDatasetInfo(options, "whiskerbench test"));
  const SimulationStats run = Simulate(options, [&](const SimFrame& frame) { writer.Write(frame); });
  writer.Close();
  if (stats != nullptr) *stats = run;
  return path;
}

}  // namespace wb
