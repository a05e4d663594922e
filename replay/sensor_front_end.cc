#include "replay/sensor_front_end.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "replay/dataset_parameters.h"

namespace wb {
namespace {

// In fast mode a still mast repeats its reading (no frozen check) and the
// healthy residual is about five times the 12-bit one.
SensorHealthOptions HealthOptionsFor(const HallSensorOptions& hall) {
  SensorHealthOptions health;
  health.clip_lsb = static_cast<int>(std::lround(hall.linear_range_mT / hall.lsb_mT));
  health.detect_frozen = !hall.fast_8bit_readout;
  if (hall.fast_8bit_readout) health.implausible_residual_mT *= 2.0;
  return health;
}

}  // namespace

WhiskerUnits UnitsOf(const DatasetHeader& header) { return {header.seed, header.mounts, SensorModelOf(header)}; }

SensorFrontEnd::SensorFrontEnd(const DatasetHeader& header, const WhiskerMask& mask,
                               const ReplayOptions& options)
    : SensorFrontEnd(UnitsOf(header), mask, options) {}

SensorFrontEnd::SensorFrontEnd(const WhiskerUnits& units, const WhiskerMask& mask, const ReplayOptions& options)
    : mounts_(units.mounts),
      zeroing_frames_(options.zeroing_frames),
      detect_faults_(options.detect_faults),
      faults_(options.faults),
      model_(units.model),
      health_(HealthOptionsFor(model_.hall)),
      inverse_(kNumWhiskers),
      monitors_(kNumWhiskers, SensorHealthMonitor(health_)),
      injector_(options.faults, health_.clip_lsb) {
  // One calibrated inverse per enabled unit, from the dataset's own rig sweep.
  for (int w = 0; w < kNumWhiskers; ++w) {
    if (!mask.test(static_cast<size_t>(w))) continue;
    const WhiskerCalibration calibration =
        FitWhiskerCalibration(SimulateCalibrationSweep(units.seed, w, model_.geometry, model_.hall, {}),
                              model_.geometry, model_.hall);
    inverse_[static_cast<size_t>(w)] =
        std::make_unique<WhiskerInverse>(calibration, model_.geometry, model_.hall, options.inverse);
  }
}

void SensorFrontEnd::Add(const SimFrame& recorded, const FrameCallback& on_frame, const UnitSet& unavailable) {
  SimFrame frame = recorded;
  const bool hall_dropped = !injector_.Apply(frame.stamp_ns, &frame.hall_lsb);
  dropped_frames_ += hall_dropped;
  if (rest_frames_.size() < static_cast<size_t>(zeroing_frames_)) {
    rest_frames_.push_back({frame, hall_dropped, unavailable});
    if (rest_frames_.size() < static_cast<size_t>(zeroing_frames_)) return;
    ZeroUnits();
    for (const HeldFrame& held : rest_frames_) {
      on_frame(held.frame, Input(held.frame, held.hall_dropped, held.unavailable));
    }
    return;
  }
  on_frame(frame, Input(frame, hall_dropped, unavailable));
}

void SensorFrontEnd::ZeroUnits() {
  const bool any_frame_kept =
      std::any_of(rest_frames_.begin(), rest_frames_.end(), [](const HeldFrame& held) { return !held.hall_dropped; });
  for (int w = 0; w < kNumWhiskers; ++w) {
    if (inverse_[static_cast<size_t>(w)] == nullptr) continue;
    if (!any_frame_kept) {
      throw std::runtime_error("every one of the " + std::to_string(rest_frames_.size()) +
                               " zeroing frames was dropped; nothing to zero the whiskers on");
    }
    std::vector<std::array<int16_t, 3>> readings;
    for (const HeldFrame& held : rest_frames_) {
      if (!held.hall_dropped && !held.unavailable.test(static_cast<size_t>(w))) {
        readings.push_back(held.frame.hall_lsb[static_cast<size_t>(w)]);
      }
    }
    if (readings.empty()) {
      inverse_[static_cast<size_t>(w)].reset();
      unzeroed_whiskers_.push_back(w);
      continue;
    }
    inverse_[static_cast<size_t>(w)]->ZeroAtRest(readings);
  }
}

EstimatorFrame SensorFrontEnd::Input(const SimFrame& frame, bool hall_dropped, const UnitSet& unavailable) {
  EstimatorFrame input;
  input.stamp_ns = frame.stamp_ns;
  input.T_odom_robot = frame.T_odom_robot;
  input.gyro_radps = frame.gyro_radps;
  input.accel_mps2 = frame.accel_mps2;
  for (int w = 0; w < kNumWhiskers && !hall_dropped; ++w) {
    const WhiskerInverse* unit = inverse_[static_cast<size_t>(w)].get();
    if (unit == nullptr) continue;
    if (unavailable.test(static_cast<size_t>(w))) {
      ++unavailable_readings_;
      continue;
    }
    SensorHealthMonitor& monitor = monitors_[static_cast<size_t>(w)];
    const std::array<int16_t, 3>& reading = frame.hall_lsb[static_cast<size_t>(w)];
    using Verdict = SensorHealthMonitor::Verdict;
    if (detect_faults_ && monitor.Observe(frame.stamp_ns, reading) != Verdict::kPlausible) continue;
    const WhiskerInverse::Deflection d = unit->Invert(reading);
    if (detect_faults_ && monitor.ObserveResidual(frame.stamp_ns, d.residual_norm_mT) != Verdict::kPlausible) {
      continue;
    }
    input.readings.push_back(NormaliseReading(w, reading, model_.hall));
    if (!d.contact) continue;
    const Eigen::Vector3d tip = TipRobot(mounts_[static_cast<size_t>(w)], d.mast_dir_whisker);
    input.contacts.push_back({w, tip});
    if (frame.in_contact[static_cast<size_t>(w)]) {
      tip_errors_m_.Append((tip - frame.tip_robot_m[static_cast<size_t>(w)]).norm());
    }
  }
  return input;
}

SensorFaultReport SensorFrontEnd::FaultReport() const {
  SensorFaultReport report;
  report.injected = faults_.faults;
  report.dropped_frame_fraction = faults_.dropped_frame_fraction;
  report.dropped_frames = dropped_frames_;
  report.detection = detect_faults_;
  for (int w = 0; w < kNumWhiskers; ++w) {
    const SensorHealthMonitor& m = monitors_[static_cast<size_t>(w)];
    if (m.excluded_readings() == 0 && m.declarations().empty()) continue;
    report.per_whisker.push_back({w, m.declarations(), m.excluded_readings()});
    report.excluded_readings += m.excluded_readings();
  }
  return report;
}

NormalisedReading NormaliseReading(int whisker, const std::array<int16_t, 3>& reading_lsb,
                                   const HallSensorOptions& hall) {
  NormalisedReading normalised;
  normalised.whisker = whisker;
  for (int a = 0; a < 3; ++a) {
    const double field_mT = reading_lsb[static_cast<size_t>(a)] * hall.lsb_mT;
    normalised.field_01[static_cast<size_t>(a)] = static_cast<float>(
        std::clamp((field_mT + hall.linear_range_mT) / (2.0 * hall.linear_range_mT), 0.0, 1.0));
  }
  return normalised;
}

}  // namespace wb
