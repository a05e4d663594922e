#include "whisker_model/whisker_inverse.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr uint64_t kSeed = 7;
constexpr int kDeflectionsPerUnit = 50;
constexpr int kRestReads = 10;  // RM3 BiasNoiseSamples

const HallUnitGeometry kGeometry;

HallSensorOptions FastReadout() {
  HallSensorOptions options;
  options.fast_8bit_readout = true;
  return options;
}

// The unit's sensor as the simulator builds it for a run (simulator/simulation.cc).
HallSensor RunSensor(int whisker, const HallSensorOptions& options) {
  return HallSensor(kGeometry, DrawHallUnitVariation(kSeed, whisker, options), options, kSeed, whisker);
}

std::vector<std::array<int16_t, 3>> ReadAtRest(HallSensor& sensor, int count) {
  std::vector<std::array<int16_t, 3>> readings;
  for (int i = 0; i < count; ++i) readings.push_back(sensor.Read(Eigen::Vector3d::UnitZ()));
  return readings;
}

// Rig calibration of every unit of kSeed, read at full 12-bit resolution (a bench rig
// needs no fast readout); computed once for all tests.
const std::vector<WhiskerCalibration>& FittedCalibrations() {
  static const std::vector<WhiskerCalibration> calibrations = [] {
    std::vector<WhiskerCalibration> fitted;
    const HallSensorOptions rig;
    for (int w = 0; w < kNumWhiskers; ++w) {
      fitted.push_back(FitWhiskerCalibration(SimulateCalibrationSweep(kSeed, w, kGeometry, rig), kGeometry, rig));
    }
    return fitted;
  }();
  return calibrations;
}

struct ErrorSummary {
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

ErrorSummary Summarize(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const auto at = [&](double quantile) {
    return values[static_cast<size_t>(std::lround(quantile * static_cast<double>(values.size() - 1)))];
  };
  return {at(0.5), at(0.95), values.back()};
}

void Report(const std::string& name, const ErrorSummary& tip_error_mm) {
  testing::Test::RecordProperty(name + "_median_mm", std::to_string(tip_error_mm.median));
  testing::Test::RecordProperty(name + "_p95_mm", std::to_string(tip_error_mm.p95));
  testing::Test::RecordProperty(name + "_max_mm", std::to_string(tip_error_mm.max));
  std::cout << name << " tip error: median " << tip_error_mm.median << " mm, p95 " << tip_error_mm.p95
            << " mm, max " << tip_error_mm.max << " mm\n";
}

struct RoundTrip {
  std::vector<double> tip_error_mm;
  std::vector<double> residual_mT;
};

// Forward (HallSensor::Read) -> inverse -> tip, for all 64 units of kSeed: zero at rest
// with 10 reads, then kDeflectionsPerUnit directions uniform over the 55 deg cap.
RoundTrip RoundTripAllUnits(const HallSensorOptions& run_options, bool calibrated) {
  const auto layout = MakeRm3WhiskerLayout();
  RandomStream directions(kSeed, "test/whisker_inverse/directions");
  RoundTrip trip;
  for (int w = 0; w < kNumWhiskers; ++w) {
    HallSensor sensor = RunSensor(w, run_options);
    WhiskerInverse inverse(calibrated ? FittedCalibrations()[static_cast<size_t>(w)] : WhiskerCalibration{},
                           kGeometry, run_options);
    inverse.ZeroAtRest(ReadAtRest(sensor, kRestReads));
    for (int i = 0; i < kDeflectionsPerUnit; ++i) {
      const double cos_theta = directions.Uniform(std::cos(55.0 * kDegToRad), 1.0);
      const double phi_rad = directions.Uniform(0.0, 2.0 * kPi);
      const double sin_theta = std::sqrt(1.0 - cos_theta * cos_theta);
      const Eigen::Vector3d truth(sin_theta * std::cos(phi_rad), sin_theta * std::sin(phi_rad), cos_theta);
      const WhiskerInverse::Deflection estimate = inverse.Invert(sensor.Read(truth));
      const WhiskerMount& mount = layout[static_cast<size_t>(w)];
      trip.tip_error_mm.push_back(1e3 * (TipRobot(mount, estimate.mast_dir_whisker) - TipRobot(mount, truth)).norm());
      trip.residual_mT.push_back(estimate.residual_norm_mT);
    }
  }
  return trip;
}

TEST(MastDirFromDeflection, FollowsTheRxRyConventionAndInvertsDeflectionFromMastDir) {
  const Eigen::Vector2d deflection_rad(0.3, -0.7);
  const Eigen::Vector3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY())) *
                                   Eigen::Vector3d::UnitZ();
  EXPECT_LT((MastDirFromDeflection(deflection_rad) - expected).norm(), 1e-15);
  EXPECT_LT((DeflectionFromMastDir(expected) - deflection_rad).norm(), 1e-15);
}

TEST(TipRobot, IsTheMountTimesTheMastLengthAlongTheMast) {
  const auto layout = MakeRm3WhiskerLayout();
  const WhiskerMount& bottom = layout[0];
  // Bottom masts hang down: at rest the tip is 0.15 m below the pivot.
  const Eigen::Vector3d tip = TipRobot(bottom, Eigen::Vector3d::UnitZ());
  EXPECT_LT((tip - (bottom.T_robot_whisker.translation() - Eigen::Vector3d(0, 0, 0.15))).norm(), 1e-12);
  // The direction is normalised.
  EXPECT_LT((TipRobot(bottom, 3.0 * Eigen::Vector3d::UnitZ()) - tip).norm(), 1e-12);
}

TEST(SimulateCalibrationSweep, ReadsTheRunsUnitWithIndependentNoise) {
  const HallSensorOptions options;
  const std::vector<CalibrationSample> sweep = SimulateCalibrationSweep(kSeed, 5, kGeometry, options);
  ASSERT_EQ(sweep.size(), 10u + 12u * 12u);
  HallSensor run = RunSensor(5, options);
  const auto run_rest = ReadAtRest(run, kRestReads);
  int equal_reads = 0;
  Eigen::Vector3d sweep_mean = Eigen::Vector3d::Zero(), run_mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < kRestReads; ++i) {
    EXPECT_EQ(sweep[static_cast<size_t>(i)].deflection_rad, Eigen::Vector2d::Zero());
    equal_reads += sweep[static_cast<size_t>(i)].reading_lsb == run_rest[static_cast<size_t>(i)];
    for (int axis = 0; axis < 3; ++axis) {
      sweep_mean[axis] += sweep[static_cast<size_t>(i)].reading_lsb[axis] * options.lsb_mT / kRestReads;
      run_mean[axis] += run_rest[static_cast<size_t>(i)][axis] * options.lsb_mT / kRestReads;
    }
  }
  EXPECT_LT(equal_reads, kRestReads);  // another noise stream ...
  // ... on the same unit: means of 10 reads agree within 4 sigma of their difference.
  EXPECT_LT((sweep_mean - run_mean).cwiseAbs().maxCoeff(), 4.0 * 0.104 * std::sqrt(2.0 / kRestReads));
  // The grid reaches 60 deg.
  EXPECT_NEAR(std::acos(MastDirFromDeflection(sweep.back().deflection_rad).z()), 60.0 * kDegToRad, 1e-12);
}

TEST(FitWhiskerCalibration, RecoversTheDrawnUnitVariation) {
  const HallSensorOptions options;
  double scale_squared_sum = 0.0;
  double worst_scale = 0.0, worst_offset_m = 0.0, worst_rotation_rad = 0.0, worst_field_offset_mT = 0.0;
  for (int w = 0; w < kNumWhiskers; ++w) {
    const WhiskerCalibration& fit = FittedCalibrations()[static_cast<size_t>(w)];
    const HallUnitVariation truth = DrawHallUnitVariation(kSeed, w, options);
    const double scale_error = fit.polarization_scale / truth.polarization_scale - 1.0;
    scale_squared_sum += scale_error * scale_error;
    worst_scale = std::max(worst_scale, std::abs(scale_error));
    worst_offset_m =
        std::max(worst_offset_m, (fit.sensor_offset_whisker_m - truth.sensor_offset_whisker_m).cwiseAbs().maxCoeff());
    worst_rotation_rad = std::max(
        worst_rotation_rad,
        Eigen::AngleAxisd(fit.ToVariation().R_whisker_sensor.transpose() * truth.R_whisker_sensor).angle());
    worst_field_offset_mT = std::max(
        worst_field_offset_mT, (fit.field_offset_sensor_mT - truth.field_offset_sensor_mT).cwiseAbs().maxCoeff());
    // The fit leaves only the reading noise (0.1 mT and 1/sqrt(12) LSB).
    EXPECT_NEAR(fit.rms_residual_mT, 0.104, 0.015) << "whisker " << w;
  }
  std::cout << "scale error RMS " << std::sqrt(scale_squared_sum / kNumWhiskers) << "; worst of 64 units: scale "
            << worst_scale << ", sensor offset " << worst_offset_m * 1e6
            << " um, rotation " << worst_rotation_rad / kDegToRad << " deg, field offset " << worst_field_offset_mT
            << " mT\n";
  // Spread drawn: 2 %, 50 um, 1 deg per axis, 0.2 mT (HallSensorOptions). The scale is
  // the loosest (0.2 % RMS, 0.58 % worst): it trades off against the sensor's axial
  // offset, 1 um of which changes the rest field by 0.1 %.
  EXPECT_LT(std::sqrt(scale_squared_sum / kNumWhiskers), 0.003);
  EXPECT_LT(worst_scale, 0.0075);
  EXPECT_LT(worst_offset_m, 0.15 * options.sensor_offset_sigma_m);
  EXPECT_LT(worst_rotation_rad, 0.2 * options.sensor_tilt_sigma_rad);
  EXPECT_LT(worst_field_offset_mT, 0.25 * options.field_offset_sigma_mT);
}

TEST(WhiskerInverse, RoundTripTipErrorIsBelow2mmAt12Bit) {
  const RoundTrip trip = RoundTripAllUnits(HallSensorOptions{}, true);
  const ErrorSummary summary = Summarize(trip.tip_error_mm);
  Report("calibrated_12bit", summary);
  EXPECT_LT(summary.median, 2.0);  // the goal
  // Measured 3.0 mm. The tail is the reading noise, not the calibration (the true unit
  // variation does no better): from 40 to 55 deg the field falls from 11 to 5.6 mT and
  // its sensitivity to the azimuth to 5.5 mT/rad, so 0.1 mT of noise moves the tip 2-3 mm.
  EXPECT_LT(summary.p95, 4.0);
}

TEST(WhiskerInverse, RoundTripTipErrorWithTheFastReadoutStaysBelow5mm) {
  const RoundTrip trip = RoundTripAllUnits(FastReadout(), true);
  const ErrorSummary summary = Summarize(trip.tip_error_mm);
  Report("calibrated_8bit", summary);
  // Measured 3.5 mm: the 16-LSB step (1.568 mT, sigma 0.45 mT uniform) is 4.5 times the
  // 12-bit noise, which scales the 12-bit median of 0.64 mm to ~2.9 mm; the low nibbles
  // latched at rest add a bias of up to +-7.5 LSB away from rest. 5 mm leaves 40 % margin.
  EXPECT_LT(summary.median, 5.0);
}

TEST(WhiskerInverse, NominalModelWithoutCalibrationIsClearlyWorse) {
  const ErrorSummary calibrated = Summarize(RoundTripAllUnits(HallSensorOptions{}, true).tip_error_mm);
  const ErrorSummary nominal = Summarize(RoundTripAllUnits(HallSensorOptions{}, false).tip_error_mm);
  Report("nominal_12bit", nominal);
  EXPECT_GT(nominal.median, 2.0);  // misses the goal ...
  EXPECT_GT(nominal.median, 3.0 * calibrated.median);  // ... by far (measured 9.2 vs 0.64 mm)
}

TEST(WhiskerInverse, WarmStartAtThePreviousSolutionNeedsASingleIteration) {
  HallSensorOptions noiseless;
  noiseless.noise_sigma_mT = 0.0;
  HallSensor sensor = RunSensor(12, noiseless);
  const WhiskerCalibration& calibration = FittedCalibrations()[12];
  const std::array<int16_t, 3> reading = sensor.Read(MastDirFromDeflection({0.4, -0.5}));
  const WhiskerInverse::Deflection cold = WhiskerInverse(calibration, kGeometry, noiseless).Invert(reading);
  EXPECT_LT((cold.deflection_rad - Eigen::Vector2d(0.4, -0.5)).norm(), 2e-3);
  WhiskerInverseOptions one_iteration;
  one_iteration.max_iterations = 1;
  const WhiskerInverse single(calibration, kGeometry, noiseless, one_iteration);
  EXPECT_LT((single.Invert(reading, cold.deflection_rad).deflection_rad - cold.deflection_rad).norm(), 1e-6);
  // From the closed-form seed one iteration is not enough: the warm start did the work.
  EXPECT_GT((single.Invert(reading).deflection_rad - cold.deflection_rad).norm(), 1e-4);
}

TEST(WhiskerInverse, ZeroingAtASaggedRestReadsTheSagBack) {
  // A side mast hangs 33 deg below the horizontal and sags ~12 mrad under gravity.
  const HallSensorOptions options;
  const Eigen::Vector2d sag_rad(0.0123, 0.0);
  const Eigen::Vector3d rest = MastDirFromDeflection(sag_rad);
  HallSensor sensor = RunSensor(48, options);
  WhiskerInverse inverse(FittedCalibrations()[48], kGeometry, options);
  std::vector<std::array<int16_t, 3>> rest_readings;
  for (int i = 0; i < kRestReads; ++i) rest_readings.push_back(sensor.Read(rest));
  inverse.ZeroAtRest(rest_readings, sag_rad);
  const WhiskerInverse::Deflection at_rest = inverse.Invert(sensor.Read(rest));
  EXPECT_LT((at_rest.deflection_rad - sag_rad).norm(), 2e-3);
  EXPECT_FALSE(at_rest.contact);
}

TEST(WhiskerInverse, ContactFlagIsFalseAtRestAndTrueAtTwoDegrees) {
  const HallSensorOptions options;
  constexpr int kReadsPerUnit = 1000;
  int false_positives = 0;
  for (int w = 0; w < kNumWhiskers; ++w) {
    HallSensor sensor = RunSensor(w, options);
    WhiskerInverse inverse(FittedCalibrations()[static_cast<size_t>(w)], kGeometry, options);
    inverse.ZeroAtRest(ReadAtRest(sensor, kRestReads));
    EXPECT_LT(inverse.contact_threshold_rad(), 0.5 * kDegToRad);
    for (int i = 0; i < kReadsPerUnit; ++i) false_positives += inverse.Invert(sensor.Read(Eigen::Vector3d::UnitZ())).contact;
    for (int j = 0; j < 8; ++j) {
      const double phi_rad = j * kPi / 4.0;
      const Eigen::Vector3d two_degrees(std::sin(2.0 * kDegToRad) * std::cos(phi_rad),
                                        std::sin(2.0 * kDegToRad) * std::sin(phi_rad), std::cos(2.0 * kDegToRad));
      EXPECT_TRUE(inverse.Invert(sensor.Read(two_degrees)).contact) << "whisker " << w << ", azimuth " << j;
    }
  }
  const double rate = static_cast<double>(false_positives) / (kNumWhiskers * kReadsPerUnit);
  std::cout << "contact false-positive rate at rest: " << rate << "\n";
  EXPECT_LE(rate, 1e-3);
}

TEST(WhiskerInverse, AllZeroReadingHasAResidualFarAboveNormal) {
  const RoundTrip trip = RoundTripAllUnits(HallSensorOptions{}, true);
  const double worst_healthy_mT = *std::max_element(trip.residual_mT.begin(), trip.residual_mT.end());
  const WhiskerInverse inverse(FittedCalibrations()[0], kGeometry, HallSensorOptions{});
  // A known TLV493D fault (RM3 re-initialises after 5 of them: [rm3-ros: Whiskers_MUX_node.cpp]).
  const double zero_mT = inverse.Invert({0, 0, 0}).residual_norm_mT;
  std::cout << "residual: worst healthy " << worst_healthy_mT << " mT, all-zero reading " << zero_mT << " mT\n";
  // Measured 0.48 and 3.2 mT. The weakest field inside the stops (3.4 mT at 1.3 rad)
  // bounds any residual, so "far above" cannot exceed ~7 times the worst healthy one.
  EXPECT_GT(zero_mT, 5.0 * worst_healthy_mT);
}

}  // namespace
}  // namespace wb
