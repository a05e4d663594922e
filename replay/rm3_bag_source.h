#pragma once

// A robot's bag (io/rm3_bag.h) as a replay's frames: one frame per WhiskerArray, with the
// odometry pose interpolated to its stamp, the IMU averaged over the frame's interval (the
// latest sample when none falls in it), and ground truth interpolated and re-anchored so that it
// starts at the odometry's first pose (an ArUco camera's world is not the robot's odom frame; a
// whiskerbench dataset's truth already is). The sensor front end turns each array's readings into
// tips with the units the bag was recorded with. docs/dataset.md, "Replaying a real-robot bag".

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/rm3_bag.h"
#include "replay/frame_source.h"
#include "replay/replay_options.h"
#include "replay/sensor_front_end.h"
#include "robot_model/whisker_configurations.h"

namespace wb {

struct Rm3BagReplayOptions {
  Rm3BagTopics topics;
  // A whiskerbench dataset recorded with the bag's robot: its seed, layout and sensor model
  // give the units and their calibration. "" = the nominal RM3 (NominalRm3Units), for a robot
  // the bench has no calibration of.
  std::string units_from;
  // Where the loops end, in the bag's clock [s], increasing; empty = one loop to the end.
  std::vector<double> loop_ends_s;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// The RM3 as designed: the bench's whisker layout, the TLV493D in the driver's fast mode
// (8-bit readout), no manufacturing spread, so the calibration is that of the nominal unit.
WhiskerUnits NominalRm3Units();

class Rm3BagSource : public FrameSource {
 public:
  // Opens and checks the bag (Rm3BagReader) and calibrates the enabled units. Throws
  // std::runtime_error for a bad bag or units dataset, std::invalid_argument for invalid options.
  Rm3BagSource(const std::string& path, const Rm3BagReplayOptions& bag, const WhiskerMask& mask,
               const ReplayOptions& options);

  const std::string& dataset_path() const override { return reader_.path(); }
  DatasetProvenance Provenance() const override;
  const std::array<WhiskerMount, kNumWhiskers>& mounts() const override { return units_.mounts; }
  // The driver's 20 Hz (its 50 ms publish interval).
  double frame_rate_hz() const override { return 1e9 / static_cast<double>(kRm3WhiskersPeriodNs); }
  double duration_s() const override;
  bool has_ground_truth() const override { return !reader_.truth().empty(); }
  std::vector<double> LoopEnds(double last_stamp_s) const override;
  uint64_t ForEachFrame(const Visitor& visit) override;
  const RecordSpool<double>& tip_errors_m() const override { return front_end_.tip_errors_m(); }
  SensorFaultReport FaultReport() const override { return front_end_.FaultReport(); }
  void Describe(RunResult* run) const override;

 private:
  Rm3BagReplayOptions bag_;
  Rm3BagReader reader_;
  WhiskerUnits units_;
  SensorFrontEnd front_end_;
  mutable std::string sha256_;
  std::string representation_;
  uint64_t whisker_messages_ = 0;
  int64_t scans_outside_coverage_ = 0;
};

}  // namespace wb
