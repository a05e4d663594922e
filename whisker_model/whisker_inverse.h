#pragma once

// Inverse of the whisker unit's sensor chain: raw TLV493D readings -> mast deflection ->
// tip position, with the per-unit calibration a rig would fit
// (docs/whiskers.md; [kent2019]). The same code serves simulated and real data,
// so it sees only what a robot has: readings, the unit's nominal design and the fitted
// calibration. Bullet-free, for use from replay/.
//
// Deflection convention (as WhiskerMast::DeflectionRad): angles (a, b) with the mast
// direction u = Rx(a) Ry(b) z = (sin b, -sin a cos b, cos a cos b) in the whisker frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "whisker_model/hall_sensor.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

// u = Rx(a) Ry(b) z for the deflection angles (a, b).
Eigen::Vector3d MastDirFromDeflection(const Eigen::Vector2d& deflection_rad);
// (a, b) of the mast direction 'mast_dir_whisker' (normalised here).
Eigen::Vector2d DeflectionFromMastDir(const Eigen::Vector3d& mast_dir_whisker);

// The parameters p of one unit that a rig fits (after [magpylib: examples_tutorial_modeling_magnets.md]), in the
// terms of HallUnitVariation. Not fitted: the magnet's lever a (the simulator draws no
// spread of it), the gap (identical to sensor_offset_whisker_m.z(), hall_sensor_test
// FieldAtSensor.SensorOffsetMovesTheSensingPoint) and a mast rest tilt (the forward model's
// hinge zero is the whisker z axis; a real rig would add two angles).
struct WhiskerCalibration {
  double polarization_scale = 1.0;
  Eigen::Vector3d sensor_offset_whisker_m = Eigen::Vector3d::Zero();
  // Sensor mounting rotation as angles (x, y, z), R_whisker_sensor = Rz Ry Rx as in
  // DrawHallUnitVariation.
  Eigen::Vector3d sensor_rotation_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_offset_sensor_mT = Eigen::Vector3d::Zero();
  // Fit quality: RMS of the per-axis residuals over the samples used.
  double rms_residual_mT = 0.0;

  HallUnitVariation ToVariation() const;
};

// One rig pose: the mast held at a known deflection, and the unit's raw reading there.
struct CalibrationSample {
  Eigen::Vector2d deflection_rad = Eigen::Vector2d::Zero();
  std::array<int16_t, 3> reading_lsb{};
};

// The rig (after [kent2019]): 'num_rest_samples' reads at rest first (the
// first read is the driver's begin(), which latches the low nibbles in fast mode), then a
// grid of inclinations theta_k = k max / n (k = 1..n) times 'num_azimuths' equally
// spaced azimuths. Kent et al. use 30 x 12; 12 x 12 up to 60 deg covers the 43-53 deg the
// bottom masts reach over the boxes (whisker_layout.h) in 154 reads, and fits the unit
// almost as well (scale error 0.20 % RMS against 0.15 % for 30 x 12, seed 7).
struct CalibrationSweepOptions {
  double max_inclination_rad = 1.0471975511965976;  // 60 deg
  int num_inclinations = 12;
  int num_azimuths = 12;
  int num_rest_samples = 10;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Drives the mast of unit 'whisker_index' through the sweep and reads its sensor, built as
// the simulator builds it: the same unit, DrawHallUnitVariation(seed, whisker_index,
// options), but with its own noise stream seeded SplitMix64(seed ^ salt), independent of
// any run's "hall/noise" stream. Throws std::invalid_argument for invalid options or sweep
// options, or a negative index.
std::vector<CalibrationSample> SimulateCalibrationSweep(uint64_t seed, int whisker_index,
                                                        const HallUnitGeometry& geometry,
                                                        const HallSensorOptions& options,
                                                        const CalibrationSweepOptions& sweep = {});

// Levenberg-Marquardt fit of the calibration to the samples, on the forward model
// FieldAtSensor_mT with central-difference Jacobians, starting from the nominal unit
// ([magpylib: examples_tutorial_modeling_magnets.md]). Samples with an axis at the linear range (clipped) are
// left out. Throws std::invalid_argument with fewer than 4 usable samples (10 unknowns,
// 3 equations each).
WhiskerCalibration FitWhiskerCalibration(const std::vector<CalibrationSample>& samples,
                                         const HallUnitGeometry& nominal,
                                         const HallSensorOptions& options);

struct WhiskerInverseOptions {
  // Gauss-Newton on the tilt vector: 2-4 iterations are expected from a warm
  // start; from the closed-form seed at 55 deg a few more.
  int max_iterations = 10;
  double step_tolerance_rad = 1e-8;
  // Central-difference step of the Jacobian (4 model evaluations).
  double jacobian_step_rad = 1e-6;
  // Inclinations are kept within the housing's hard stops (MastOptions::max_deflection_rad).
  double max_inclination_rad = 1.3;
  // Contact when the deflection from the zeroed rest exceeds this many standard
  // deviations of the reading noise mapped to an angle (contact_threshold_rad()). For a
  // 2-D Gaussian, P(|d| > k sigma) = exp(-k^2 / 2): 4e-6 at k = 5.
  double contact_threshold_sigmas = 5.0;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Inverse model of one unit in three steps (docs/whiskers.md): 1 zeroing, 2 closed-form seed,
// 3 Gauss-Newton on the tilt vector.
class WhiskerInverse {
 public:
  struct Deflection {
    Eigen::Vector2d deflection_rad = Eigen::Vector2d::Zero();     // (a, b)
    Eigen::Vector3d mast_dir_whisker = Eigen::Vector3d::UnitZ();  // unit
    // |B_meas - B_model| at the solution, the health check of step 3 (external fields, crosstalk,
    // faulty sensor; docs/reliability.md). Healthy, calibrated, up to 55 deg:
    // median 0.07 / p99 0.28 mT at 12 bit, 0.43 / 1.4 mT in fast mode. It cannot exceed
    // the distance to the nearest model field: an all-zero reading scores 3.2 mT (the
    // field is 3.4 mT at the stops), clear at 12 bit but not in fast mode, where all-zero
    // frames need RM3's explicit check (MAX_READS_ZEROS).
    double residual_norm_mT = 0.0;
    // Deflected from the zeroed rest by more than contact_threshold_rad().
    bool contact = false;
  };

  // 'options' supplies the readout (LSB, noise, fast mode, dipole or cylinder model).
  // Throws std::invalid_argument for invalid options or inverse options.
  WhiskerInverse(const WhiskerCalibration& calibration, const HallUnitGeometry& geometry,
                 const HallSensorOptions& options, const WhiskerInverseOptions& inverse_options = {});

  // Zeroing (step 1, as RM3's rest bias [rm3-ros: whisker_helpers.py]), model-based: the field offset becomes
  // mean(rest readings) - model field at 'rest_deflection_rad', which also absorbs slow
  // offset drift and, in fast mode, the latched low nibbles. The mast's rest deflection
  // must be supplied when it is not zero: the bottom masts hang along gravity, but the
  // side masts sag ~12 mrad (K theta = m g L/2 cos 33 deg, WhiskerMast). Left at zero,
  // a side mast's sag goes into the offset: it then reads as undeflected at rest, and
  // deflections elsewhere are off by about the sag (~1.8 mm at the tip). The contact
  // flag counts from this rest either way. Throws std::invalid_argument for no readings.
  void ZeroAtRest(const std::vector<std::array<int16_t, 3>>& rest_readings,
                  const Eigen::Vector2d& rest_deflection_rad = Eigen::Vector2d::Zero());

  // Closed-form seed (step 2), or the warm start (e.g. the previous frame's deflection),
  // then Gauss-Newton on the tilt vector (step 3).
  Deflection Invert(const std::array<int16_t, 3>& reading_lsb,
                    const std::optional<Eigen::Vector2d>& warm_start_rad = std::nullopt) const;

  // Reading noise (Gaussian plus uniform quantisation of the effective step: 1 LSB, or
  // 16 LSB in fast mode) over the lateral sensitivity dB_x/dtheta at rest, times
  // contact_threshold_sigmas: 5.2 mrad (0.30 deg) at 12 bit, 23 mrad (1.3 deg) in fast mode.
  double contact_threshold_rad() const { return contact_threshold_rad_; }
  const WhiskerCalibration& calibration() const { return calibration_; }

 private:
  Eigen::Vector3d ModelField_mT(const Eigen::Vector3d& mast_dir_whisker) const;
  Eigen::Vector2d ClosedFormTilt(const Eigen::Vector3d& field_mT) const;

  WhiskerCalibration calibration_;
  HallUnitVariation variation_;
  HallUnitGeometry geometry_;
  HallSensorOptions options_;
  WhiskerInverseOptions inverse_options_;
  Eigen::Vector3d rest_dir_whisker_ = Eigen::Vector3d::UnitZ();
  double contact_threshold_rad_ = 0.0;
  // beta(theta) = atan2(|B_xy|, B_z) of the unit's field without offset, rotated back to
  // the whisker frame, at azimuth 0 on a 1 deg grid: the LUT of step 2.
  std::vector<double> beta_lut_rad_;
};

// Tip in the robot frame: T_robot_whisker * (L u) [rm3-gazebo: scripts/whisker_state_visualizer.py].
Eigen::Vector3d TipRobot(const WhiskerMount& mount, const Eigen::Vector3d& mast_dir_whisker);

}  // namespace wb
