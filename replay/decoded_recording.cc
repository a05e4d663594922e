#include "replay/decoded_recording.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "replay/sensor_front_end.h"

namespace wb {
namespace {

// Exactly (the plan's text form rounds start times to the millisecond).
bool SameFaults(const SensorFaultPlan& a, const SensorFaultPlan& b) {
  if (a.faults.size() != b.faults.size() || a.dropped_frame_fraction != b.dropped_frame_fraction || a.seed != b.seed) {
    return false;
  }
  for (size_t i = 0; i < a.faults.size(); ++i) {
    const SensorFault &fa = a.faults[i], &fb = b.faults[i];
    if (fa.kind != fb.kind || fa.target != fb.target || fa.start_s != fb.start_s || fa.drift_per_s != fb.drift_per_s) {
      return false;
    }
  }
  return true;
}

// Everything of the front end's options a decoded frame depends on.
bool SameFrontEnd(const ReplayOptions& a, const ReplayOptions& b) {
  const WhiskerInverseOptions &ia = a.inverse, &ib = b.inverse;
  return a.zeroing_frames == b.zeroing_frames && a.detect_faults == b.detect_faults &&
         ia.max_iterations == ib.max_iterations && ia.step_tolerance_rad == ib.step_tolerance_rad &&
         ia.jacobian_step_rad == ib.jacobian_step_rad && ia.max_inclination_rad == ib.max_inclination_rad &&
         ia.contact_threshold_sigmas == ib.contact_threshold_sigmas &&
         SameFaults(a.faults, b.faults);
}

bool Enabled(const WhiskerMask& mask, int whisker) { return mask.test(static_cast<size_t>(whisker)); }

}  // namespace

DecodedRecording DecodeRecording(const std::string& dataset_path, const std::string& dataset_sha256,
                                 const WhiskerMask& units, const ReplayOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("replay: " + why);
  const DatasetReader reader(dataset_path);
  DecodedRecording decoded;
  decoded.dataset_path = dataset_path;
  decoded.dataset_sha256 = dataset_sha256;
  decoded.header = reader.header();
  decoded.units = units;
  decoded.front_end_options = options;
  SensorFrontEnd front_end(decoded.header, units, options);
  const auto keep = [&](const SimFrame& frame, const EstimatorFrame& input) {
    DecodedFrame d;
    d.T_world_robot = frame.T_world_robot;
    d.all_units = input;
    d.contact_tip_error_m.reserve(input.contacts.size());
    for (const TipObservation& c : input.contacts) {
      const size_t w = static_cast<size_t>(c.whisker);
      // As SensorFrontEnd measures its tip errors.
      d.contact_tip_error_m.push_back(frame.in_contact[w] ? (c.tip_robot_m - frame.tip_robot_m[w]).norm()
                                                          : std::numeric_limits<double>::quiet_NaN());
    }
    decoded.frames.push_back(std::move(d));
  };
  reader.ForEachFrame([&](const SimFrame& recorded) { front_end.Add(recorded, keep); });
  decoded.fault_report = front_end.FaultReport();
  return decoded;
}

EstimatorFrame MaskedInput(const DecodedFrame& frame, const WhiskerMask& mask, RecordSpool<double>* tip_errors_m) {
  const EstimatorFrame& all = frame.all_units;
  EstimatorFrame input;
  input.stamp_ns = all.stamp_ns;
  input.T_odom_robot = all.T_odom_robot;
  input.gyro_radps = all.gyro_radps;
  input.accel_mps2 = all.accel_mps2;
  for (const NormalisedReading& r : all.readings) {
    if (Enabled(mask, r.whisker)) input.readings.push_back(r);
  }
  for (size_t i = 0; i < all.contacts.size(); ++i) {
    if (!Enabled(mask, all.contacts[i].whisker)) continue;
    input.contacts.push_back(all.contacts[i]);
    if (!std::isnan(frame.contact_tip_error_m[i])) tip_errors_m->Append(frame.contact_tip_error_m[i]);
  }
  return input;
}

SensorFaultReport MaskedFaultReport(const SensorFaultReport& report, const WhiskerMask& mask) {
  SensorFaultReport masked = report;
  masked.per_whisker.clear();
  masked.excluded_readings = 0;
  for (const WhiskerHealth& health : report.per_whisker) {
    if (!Enabled(mask, health.whisker)) continue;
    masked.per_whisker.push_back(health);
    masked.excluded_readings += health.excluded_readings;
  }
  return masked;
}

std::string WhyNotReplayable(const DecodedRecording& decoded, const ReplayOptions& options, const WhiskerMask& mask) {
  if (!SameFrontEnd(decoded.front_end_options, options)) {
    return "the recording was decoded with other front-end options (zeroing, inverse, faults or detection)";
  }
  if ((mask & ~decoded.units).any()) {
    return "configuration " + options.configuration + " enables whiskers that were not decoded";
  }
  return "";
}

}  // namespace wb
