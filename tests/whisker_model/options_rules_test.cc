// The rules of the whisker model's options structs (HallSensorOptions,
// SensorHealthOptions, CalibrationSweepOptions, WhiskerInverseOptions,
// WhiskerLayoutOptions), one test each, and the entry points that check them.

#include <gtest/gtest.h>

#include <string>

#include "tests/common/broken_rule.h"
#include "whisker_model/hall_sensor.h"
#include "whisker_model/sensor_faults.h"
#include "whisker_model/whisker_inverse.h"
#include "whisker_model/whisker_layout.h"

namespace wb {
namespace {

INSTANTIATE_TEST_SUITE_P(
    HallSensorOptions, RuleTest,
    testing::Values(
        Broken<HallSensorOptions>("NoiseMustNotBeNegative", [](HallSensorOptions* o) { o->noise_sigma_mT = -0.1; },
                                  "noise_sigma_mT must not be negative, got -0.1"),
        Broken<HallSensorOptions>("LinearRangeMustBePositive", [](HallSensorOptions* o) { o->linear_range_mT = 0.0; },
                                  "linear_range_mT must be positive, got 0"),
        Broken<HallSensorOptions>("LsbMustBePositive", [](HallSensorOptions* o) { o->lsb_mT = -0.098; },
                                  "lsb_mT must be positive, got -0.098"),
        Broken<HallSensorOptions>("PolarizationSpreadMustNotBeNegative",
                                  [](HallSensorOptions* o) { o->polarization_scale_sigma = -0.02; },
                                  "polarization_scale_sigma must not be negative, got -0.02"),
        Broken<HallSensorOptions>("SensorOffsetSpreadMustNotBeNegative",
                                  [](HallSensorOptions* o) { o->sensor_offset_sigma_m = -5e-5; },
                                  "sensor_offset_sigma_m must not be negative, got -5e-05"),
        Broken<HallSensorOptions>("SensorTiltSpreadMustNotBeNegative",
                                  [](HallSensorOptions* o) { o->sensor_tilt_sigma_rad = -0.5; },
                                  "sensor_tilt_sigma_rad must not be negative, got -0.5"),
        Broken<HallSensorOptions>("FieldOffsetSpreadMustNotBeNegative",
                                  [](HallSensorOptions* o) { o->field_offset_sigma_mT = -0.2; },
                                  "field_offset_sigma_mT must not be negative, got -0.2")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    SensorHealthOptions, RuleTest,
    testing::Values(
        Broken<SensorHealthOptions>("ZeroReadsNeedsAtLeastOne",
                                    [](SensorHealthOptions* o) { o->zero_reads_to_fault = 0; },
                                    "zero_reads_to_fault must be at least 1, got 0"),
        Broken<SensorHealthOptions>("FrozenNeedsARepeatedFrame",
                                    [](SensorHealthOptions* o) { o->frozen_frames_to_fault = 1; },
                                    "frozen_frames_to_fault must be at least 2, got 1"),
        Broken<SensorHealthOptions>("ImplausibleResidualMustBePositive",
                                    [](SensorHealthOptions* o) { o->implausible_residual_mT = 0.0; },
                                    "implausible_residual_mT must be positive, got 0"),
        Broken<SensorHealthOptions>("ImplausibleFramesNeedsAtLeastOne",
                                    [](SensorHealthOptions* o) { o->implausible_frames_to_fault = 0; },
                                    "implausible_frames_to_fault must be at least 1, got 0"),
        Broken<SensorHealthOptions>("RecoveryNeedsAtLeastOneFrame",
                                    [](SensorHealthOptions* o) { o->healthy_frames_to_recover = -3; },
                                    "healthy_frames_to_recover must be at least 1, got -3"),
        Broken<SensorHealthOptions>("ClipMustBeAtLeastOneLsb", [](SensorHealthOptions* o) { o->clip_lsb = 0; },
                                    "clip_lsb must be at least 1, got 0")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    CalibrationSweepOptions, RuleTest,
    testing::Values(
        Broken<CalibrationSweepOptions>("InclinationMustBeBelowAQuarterTurn",
                                        [](CalibrationSweepOptions* o) { o->max_inclination_rad = 2.0; },
                                        "max_inclination_rad must be in (0, pi/2), got 2"),
        Broken<CalibrationSweepOptions>("InclinationsNeedsAtLeastOne",
                                        [](CalibrationSweepOptions* o) { o->num_inclinations = 0; },
                                        "num_inclinations must be at least 1, got 0"),
        Broken<CalibrationSweepOptions>("AzimuthsNeedsAtLeastOne",
                                        [](CalibrationSweepOptions* o) { o->num_azimuths = 0; },
                                        "num_azimuths must be at least 1, got 0"),
        Broken<CalibrationSweepOptions>("RestSamplesMustNotBeNegative",
                                        [](CalibrationSweepOptions* o) { o->num_rest_samples = -1; },
                                        "num_rest_samples must not be negative, got -1")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    WhiskerInverseOptions, RuleTest,
    testing::Values(
        Broken<WhiskerInverseOptions>("IterationsNeedsAtLeastOne",
                                      [](WhiskerInverseOptions* o) { o->max_iterations = 0; },
                                      "max_iterations must be at least 1, got 0"),
        Broken<WhiskerInverseOptions>("StepToleranceMustNotBeNegative",
                                      [](WhiskerInverseOptions* o) { o->step_tolerance_rad = -1e-8; },
                                      "step_tolerance_rad must not be negative, got -1e-08"),
        Broken<WhiskerInverseOptions>("JacobianStepMustBePositive",
                                      [](WhiskerInverseOptions* o) { o->jacobian_step_rad = 0.0; },
                                      "jacobian_step_rad must be positive, got 0"),
        Broken<WhiskerInverseOptions>("InclinationMustBeBelowAHalfTurn",
                                      [](WhiskerInverseOptions* o) { o->max_inclination_rad = 3.2; },
                                      "max_inclination_rad must be in (0, pi), got 3.2"),
        Broken<WhiskerInverseOptions>("ContactThresholdMustBePositive",
                                      [](WhiskerInverseOptions* o) { o->contact_threshold_sigmas = -5.0; },
                                      "contact_threshold_sigmas must be positive, got -5")),
    RuleName);

INSTANTIATE_TEST_SUITE_P(
    WhiskerLayoutOptions, RuleTest,
    testing::Values(
        Broken<WhiskerLayoutOptions>("MastLengthMustBePositive", [](WhiskerLayoutOptions* o) { o->mast_length_m = 0.0; },
                                     "mast_length_m must be positive, got 0"),
        Broken<WhiskerLayoutOptions>("PitchMustBePositive", [](WhiskerLayoutOptions* o) { o->pitch_m = -0.075; },
                                     "pitch_m must be positive, got -0.075"),
        Broken<WhiskerLayoutOptions>("BottomArraysGoFromLeftToRight",
                                     [](WhiskerLayoutOptions* o) { o->bottom_array_y_m[3] = 0.05; },
                                     "bottom_array_y_m must decrease from left to right, got 0.04 then 0.05"),
        Broken<WhiskerLayoutOptions>("BottomPivotHeightMustBePositive",
                                     [](WhiskerLayoutOptions* o) { o->bottom_pivot_height_m = 0.0; },
                                     "bottom_pivot_height_m must be positive, got 0"),
        Broken<WhiskerLayoutOptions>("SideArrayOffsetMustBePositive",
                                     [](WhiskerLayoutOptions* o) { o->side_array_y_m = -0.4; },
                                     "side_array_y_m must be positive, got -0.4"),
        Broken<WhiskerLayoutOptions>("SidePivotHeightMustBePositive",
                                     [](WhiskerLayoutOptions* o) { o->side_pivot_height_m = 0.0; },
                                     "side_pivot_height_m must be positive, got 0"),
        Broken<WhiskerLayoutOptions>("SideTiltPointsBetweenHorizontalAndDown",
                                     [](WhiskerLayoutOptions* o) { o->side_tilt_rad = 1.0; },
                                     "side_tilt_rad must be in [pi/2, pi], got 1")),
    RuleName);

TEST(WhiskerModelOptions, DefaultsAndTheReplaysHealthOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(HallSensorOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(SensorHealthOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(CalibrationSweepOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(WhiskerInverseOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(WhiskerLayoutOptions{}.IsValid(&why)) << why;
  // RunReplay in fast mode: no frozen check, twice the residual.
  SensorHealthOptions fast;
  fast.detect_frozen = false;
  fast.implausible_residual_mT *= 2.0;
  EXPECT_TRUE(fast.IsValid(&why)) << why;
}

TEST(WhiskerModelOptions, EntryPointsRejectInvalidOptionsWithTheRule) {
  HallSensorOptions hall;
  hall.lsb_mT = 0.0;
  EXPECT_EQ(InvalidArgumentOf([&] { DrawHallUnitVariation(1, 0, hall); }),
            "DrawHallUnitVariation: lsb_mT must be positive, got 0");
  CalibrationSweepOptions sweep;
  sweep.num_azimuths = 0;
  EXPECT_EQ(InvalidArgumentOf([&] { SimulateCalibrationSweep(1, 0, HallUnitGeometry{}, HallSensorOptions{}, sweep); }),
            "SimulateCalibrationSweep: sweep: num_azimuths must be at least 1, got 0");
  WhiskerInverseOptions inverse;
  inverse.max_iterations = 0;
  EXPECT_EQ(InvalidArgumentOf([&] {
              WhiskerInverse(WhiskerCalibration{}, HallUnitGeometry{}, HallSensorOptions{}, inverse);
            }),
            "WhiskerInverse: inverse_options: max_iterations must be at least 1, got 0");
  SensorHealthOptions health;
  health.clip_lsb = 0;
  EXPECT_EQ(InvalidArgumentOf([&] { SensorHealthMonitor monitor(health); }),
            "SensorHealthMonitor: clip_lsb must be at least 1, got 0");
  WhiskerLayoutOptions layout;
  layout.pitch_m = 0.0;
  EXPECT_EQ(InvalidArgumentOf([&] { MakeRm3WhiskerLayout(layout); }),
            "MakeRm3WhiskerLayout: pitch_m must be positive, got 0");
}

}  // namespace
}  // namespace wb
