// The sensor front end on a short simulated dataset: frames held for
// zeroing, then each turned into the estimator's input from the enabled
// whiskers only, with injected faults and what the monitors made of them.

#include "replay/sensor_front_end.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/dataset_reader.h"
#include "tests/replay/line_recording.h"

namespace wb {
namespace {

// The first 3 s of the line track: the robot stands still for 2 s, then drives.
const std::string& ShortDataset() {
  static const std::string path = RecordLineTrack("sensor_front_end_line_3s.mcap", 3.0);
  return path;
}

struct Passed {
  SimFrame frame;
  EstimatorFrame input;
};

// Every frame of the dataset through a front end; what it passed on, in order.
std::vector<Passed> RunFrontEnd(SensorFrontEnd& front_end, const DatasetReader& reader) {
  std::vector<Passed> passed;
  reader.ForEachFrame([&](const SimFrame& recorded) {
    front_end.Add(recorded, [&](const SimFrame& frame, const EstimatorFrame& input) {
      passed.push_back({frame, input});
    });
  });
  return passed;
}

TEST(SensorFrontEnd, HoldsTheZeroingFramesBackThenPassesEveryFrameOnInOrder) {
  const DatasetReader reader(ShortDataset());
  ReplayOptions options;
  options.zeroing_frames = 10;
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration("S2"), options);
  std::vector<size_t> passed_after;
  std::vector<int64_t> stamps_ns;
  reader.ForEachFrame([&](const SimFrame& recorded) {
    front_end.Add(recorded, [&](const SimFrame& frame, const EstimatorFrame& input) {
      EXPECT_EQ(input.stamp_ns, frame.stamp_ns);
      stamps_ns.push_back(frame.stamp_ns);
    });
    passed_after.push_back(stamps_ns.size());
  });
  ASSERT_GT(passed_after.size(), 20u);
  for (size_t k = 0; k < 9; ++k) EXPECT_EQ(passed_after[k], 0u) << k;
  EXPECT_EQ(passed_after[9], 10u);
  EXPECT_EQ(passed_after[10], 11u);
  EXPECT_EQ(stamps_ns.size(), passed_after.size());
  for (size_t k = 1; k < stamps_ns.size(); ++k) EXPECT_GT(stamps_ns[k], stamps_ns[k - 1]);
}

TEST(SensorFrontEnd, OnlyEnabledWhiskersGiveReadingsAndContacts) {
  const DatasetReader reader(ShortDataset());
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration("custom:5,40"), ReplayOptions{});
  size_t readings = 0;
  for (const Passed& p : RunFrontEnd(front_end, reader)) {
    EXPECT_EQ(p.input.T_odom_robot.matrix(), p.frame.T_odom_robot.matrix());
    for (const NormalisedReading& r : p.input.readings) EXPECT_TRUE(r.whisker == 5 || r.whisker == 40) << r.whisker;
    for (const TipObservation& c : p.input.contacts) EXPECT_TRUE(c.whisker == 5 || c.whisker == 40) << c.whisker;
    readings += p.input.readings.size();
  }
  EXPECT_GT(readings, 0u);
}

TEST(SensorFrontEnd, CannotZeroWhenEveryZeroingFrameIsDropped) {
  const DatasetReader reader(ShortDataset());
  ReplayOptions options;
  options.faults.dropped_frame_fraction = 1.0;
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration("S2"), options);
  try {
    RunFrontEnd(front_end, reader);
    FAIL() << "zeroed on dropped frames";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "every one of the 10 zeroing frames was dropped; nothing to zero the whiskers on");
  }
}

TEST(SensorFrontEnd, ReportsTheInjectedFaultsAndWhatTheMonitorDeclared) {
  const DatasetReader reader(ShortDataset());
  ReplayOptions options;
  options.faults = ParseSensorFaultPlan("zero:1@1", 1);
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration("S2"), options);
  for (const Passed& p : RunFrontEnd(front_end, reader)) {
    if (p.frame.stamp_ns < 1'000'000'000) continue;
    for (const NormalisedReading& r : p.input.readings) EXPECT_NE(r.whisker, 1) << p.frame.stamp_ns;
  }
  const SensorFaultReport report = front_end.FaultReport();
  ASSERT_EQ(report.injected.size(), 1u);
  EXPECT_EQ(report.injected[0].kind, SensorFaultKind::kZero);
  EXPECT_TRUE(report.detection);
  EXPECT_EQ(report.dropped_frames, 0);
  ASSERT_EQ(report.per_whisker.size(), 1u);
  EXPECT_EQ(report.per_whisker[0].whisker, 1);
  ASSERT_FALSE(report.per_whisker[0].declared.empty());
  EXPECT_EQ(report.per_whisker[0].declared.front().kind, "zero");
  EXPECT_GT(report.per_whisker[0].excluded_readings, 150);
  EXPECT_EQ(report.excluded_readings, report.per_whisker[0].excluded_readings);
}

TEST(SensorFrontEnd, WithoutDetectionNoReadingIsExcluded) {
  const DatasetReader reader(ShortDataset());
  ReplayOptions options;
  options.faults = ParseSensorFaultPlan("zero:1@1", 1);
  options.detect_faults = false;
  SensorFrontEnd front_end(reader.header(), ParseWhiskerConfiguration("S2"), options);
  RunFrontEnd(front_end, reader);
  const SensorFaultReport report = front_end.FaultReport();
  EXPECT_FALSE(report.detection);
  EXPECT_TRUE(report.per_whisker.empty());
  EXPECT_EQ(report.excluded_readings, 0);
}

TEST(SensorFrontEnd, NormalisesAReadingPerAxisLinearlyOverTheSensorsLinearRange) {
  HallSensorOptions hall;  // +-130 mT at 0.098 mT per LSB
  const int16_t clip_lsb = static_cast<int16_t>(std::lround(hall.linear_range_mT / hall.lsb_mT));
  const NormalisedReading r = NormaliseReading(7, {0, clip_lsb, static_cast<int16_t>(-clip_lsb)}, hall);
  EXPECT_EQ(r.whisker, 7);
  EXPECT_FLOAT_EQ(r.field_01[0], 0.5f);
  EXPECT_NEAR(r.field_01[1], 1.0, 1e-3);
  EXPECT_NEAR(r.field_01[2], 0.0, 1e-3);
  const NormalisedReading quarter = NormaliseReading(0, {static_cast<int16_t>(-clip_lsb / 2), 0, 0}, hall);
  EXPECT_NEAR(quarter.field_01[0], 0.25, 1e-3);
}

}  // namespace
}  // namespace wb
