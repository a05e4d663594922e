#pragma once

// What a dataset's "parameters" metadata (robot_model SimulationOptionsToJson)
// says about how it was recorded: the sensor model and the track.

#include <string>

#include "io/dataset_reader.h"
#include "robot_model/tracks.h"
#include "whisker_model/hall_sensor.h"

namespace wb {

// The sensor model a dataset was recorded with, from its "parameters" metadata
// (robot_model SimulationOptionsToJson); defaults where a key is absent.
void SensorModelFromParameters(const std::string& parameters_json, HallUnitGeometry* geometry,
                               HallSensorOptions* options);

struct SensorModel {
  HallUnitGeometry geometry;
  HallSensorOptions hall;
};
// The same, of a dataset's header.
SensorModel SensorModelOf(const DatasetHeader& header);

// The track a dataset was recorded on, whose loop starts split the metrics
// into loops: name and loops from the header, the rest from the "parameters"
// metadata (SimulationOptionsToJson); TrackOptions' defaults where a key is
// absent (the simulation writes the track seed, the warm-up turns and the
// start only when they differ from them).
TrackOptions TrackOptionsOfDataset(const DatasetHeader& header);

}  // namespace wb
