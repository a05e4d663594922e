#include "replay/dataset_parameters.h"

#include <nlohmann/json.hpp>

namespace wb {

void SensorModelFromParameters(const std::string& parameters_json, HallUnitGeometry* geometry,
                               HallSensorOptions* options) {
  if (parameters_json.empty()) return;
  const nlohmann::json p = nlohmann::json::parse(parameters_json);
  if (!p.contains("hall")) return;
  const nlohmann::json& h = p["hall"];
  options->noise_sigma_mT = h.value("noise_sigma_mT", options->noise_sigma_mT);
  options->lsb_mT = h.value("lsb_mT", options->lsb_mT);
  options->linear_range_mT = h.value("linear_range_mT", options->linear_range_mT);
  options->fast_8bit_readout = h.value("fast_8bit_readout", options->fast_8bit_readout);
  geometry->magnet.diameter_m = h.value("magnet_diameter_m", geometry->magnet.diameter_m);
  geometry->magnet.height_m = h.value("magnet_height_m", geometry->magnet.height_m);
  geometry->magnet.polarization_T = h.value("polarization_T", geometry->magnet.polarization_T);
  geometry->pivot_to_magnet_centre_m = h.value("pivot_to_magnet_centre_m", geometry->pivot_to_magnet_centre_m);
  geometry->magnet_to_sensor_gap_m = h.value("magnet_to_sensor_gap_m", geometry->magnet_to_sensor_gap_m);
}

SensorModel SensorModelOf(const DatasetHeader& header) {
  SensorModel model;
  SensorModelFromParameters(header.parameters_json, &model.geometry, &model.hall);
  return model;
}

TrackOptions TrackOptionsOfDataset(const DatasetHeader& header) {
  TrackOptions track;
  track.name = header.track;
  track.loops = header.loops;
  if (header.parameters_json.empty()) return track;
  const nlohmann::json p = nlohmann::json::parse(header.parameters_json);
  if (!p.contains("track")) return track;
  const nlohmann::json& t = p["track"];
  // Not the dataset's seed: that seeds the noise; the random track's layout has its own (tracks.h).
  track.seed = t.value("seed", track.seed);
  track.speed_mps = t.value("speed_mps", track.speed_mps);
  track.spin_rate_radps = t.value("spin_rate_radps", track.spin_rate_radps);
  track.settle_s = t.value("settle_s", track.settle_s);
  track.spin_warmup_turns = t.value("spin_warmup_turns", track.spin_warmup_turns);
  if (t.contains("start")) {
    const nlohmann::json& start = t["start"];
    track.start = Pose2{start.at("x_m").get<double>(), start.at("y_m").get<double>(), start.at("yaw_rad").get<double>()};
  }
  return track;
}

}  // namespace wb
