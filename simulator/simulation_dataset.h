#pragma once

// The provenance a simulated run records in its dataset: the one place that
// joins robot_model's options with replay's DatasetInfo (replay itself never
// sees the simulator). Used by `whiskerbench simulate` and by the tests that
// write real datasets.

#include <string>

#include "io/dataset_writer.h"
#include "simulator/simulation.h"

namespace wb {

inline DatasetInfo MakeDatasetInfo(const SimulationOptions& options, const std::string& library) {
  DatasetInfo info;
  info.seed = options.seed;
  info.track = options.track.name;
  info.loops = options.track.loops;
  info.sensor_rate_hz = options.sensor_rate_hz;
  info.mounts = MakeRm3WhiskerLayout(options.robot.layout);
  info.hall_lsb_mT = static_cast<float>(options.hall.lsb_mT);
  info.rm3_representation = options.rm3_representation;
  info.library = library;
  info.metadata["parameters"] = SimulationOptionsToJson(options).dump();
  return info;
}

}  // namespace wb
