#pragma once

// The replay's sensor front end: recorded frames in, the estimator's input
// out. Each frame's raw Hall readings get the injected faults first; each
// enabled unit's calibrated inverse model (calibrated on the dataset's seeded
// rig sweep, zeroed on the first frames while the robot stands still) turns
// its reading into a tip point, unless its health monitor finds the reading
// implausible or the unit faulty.

#include <array>
#include <bitset>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "common/record_spool.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
#include "replay/replay_options.h"
#include "replay/run_result.h"
#include "robot_model/sim_frame.h"
#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"
#include "whisker_model/sensor_faults.h"
#include "whisker_model/whisker_inverse.h"

namespace wb {

// The robot's whisker units: where they sit, their sensor model, and the seed
// their manufacturing spread (hall_sensor.h) and calibration rig sweep were drawn with.
struct WhiskerUnits {
  uint64_t seed = 0;
  std::array<WhiskerMount, kNumWhiskers> mounts{};
  SensorModel model;
};
// The units a dataset was recorded with (its header and "parameters" metadata).
WhiskerUnits UnitsOf(const DatasetHeader& header);

class SensorFrontEnd {
 public:
  // A frame as the front end passed it on (with its injected faults) and the
  // estimator's input made of it.
  using FrameCallback = std::function<void(const SimFrame& frame, const EstimatorFrame& input)>;
  // Whiskers without a usable reading in a frame (a bag's absent or has_error entries).
  using UnitSet = std::bitset<kNumWhiskers>;

  // Calibrates one inverse per whisker enabled in 'mask', with the sensor
  // model of the dataset's "parameters" metadata (dataset_parameters.h).
  SensorFrontEnd(const DatasetHeader& header, const WhiskerMask& mask, const ReplayOptions& options);
  // The same for the given units.
  SensorFrontEnd(const WhiskerUnits& units, const WhiskerMask& mask, const ReplayOptions& options);

  // Takes the next recorded frame. The first options.zeroing_frames frames
  // are held until the units are zeroed on them (dropped ones left out), then
  // passed on in order; every later frame is passed on at once. The readings
  // of `unavailable` units are not used; an enabled unit with no reading in
  // any zeroing frame is left out of the run (unzeroed_whiskers). Throws
  // std::runtime_error when every zeroing frame was dropped.
  void Add(const SimFrame& recorded, const FrameCallback& on_frame, const UnitSet& unavailable = {});

  // Whole frames the injected faults dropped.
  int64_t dropped_frames() const { return dropped_frames_; }
  // Readings of enabled units that Add was told were unavailable.
  int64_t unavailable_readings() const { return unavailable_readings_; }
  // Enabled units left out because no zeroing frame had a reading of theirs.
  const std::vector<int>& unzeroed_whiskers() const { return unzeroed_whiskers_; }
  // Inverse-model tip against the true tip, per contact of an enabled whisker in contact.
  const RecordSpool<double>& tip_errors_m() const { return tip_errors_m_; }
  // The faults injected and what the health monitors made of them.
  SensorFaultReport FaultReport() const;

 private:
  void ZeroUnits();
  EstimatorFrame Input(const SimFrame& frame, bool hall_dropped, const UnitSet& unavailable);

  std::array<WhiskerMount, kNumWhiskers> mounts_;
  int zeroing_frames_;
  bool detect_faults_;
  SensorFaultPlan faults_;
  SensorModel model_;  // the dataset's
  SensorHealthOptions health_;
  std::vector<std::unique_ptr<WhiskerInverse>> inverse_;  // per whisker; null when disabled
  std::vector<SensorHealthMonitor> monitors_;
  SensorFaultInjector injector_;

  // A frame held for zeroing, with what Add was told and found of it.
  struct HeldFrame {
    SimFrame frame;
    bool hall_dropped = false;
    UnitSet unavailable;
  };
  std::vector<HeldFrame> rest_frames_;
  int64_t dropped_frames_ = 0;
  int64_t unavailable_readings_ = 0;
  std::vector<int> unzeroed_whiskers_;
  RecordSpool<double> tip_errors_m_{"tip errors"};
};

// A raw reading as place recognition takes it (EstimatorFrame::readings): each
// axis mapped linearly from [-linear range, +linear range] to [0, 1].
NormalisedReading NormaliseReading(int whisker, const std::array<int16_t, 3>& reading_lsb,
                                   const HallSensorOptions& hall);

}  // namespace wb
