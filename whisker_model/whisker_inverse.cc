#include "whisker_model/whisker_inverse.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// Salt of the rig's noise stream, so a sweep's noise never repeats a run's (an arbitrary
// constant; changing it changes every simulated calibration).
constexpr uint64_t kSweepNoiseSalt = 0xca11b4a7e5eedULL;

// RM3 fast readout refreshes only the upper 8 of 12 bits [tlv493d-lib: Tlv493d.h].
constexpr double kFastReadoutStepLsb = 16.0;

// Mast direction of the tilt vector t = theta (cos phi, sin phi) (docs/whiskers.md).
Eigen::Vector3d MastDirFromTilt(const Eigen::Vector2d& tilt_rad) {
  const double theta_rad = tilt_rad.norm();
  // sin(theta) / theta -> 1 at rest, where the tilt direction is irrelevant.
  const double sinc = theta_rad > 1e-12 ? std::sin(theta_rad) / theta_rad : 1.0;
  return Eigen::Vector3d(sinc * tilt_rad.x(), sinc * tilt_rad.y(), std::cos(theta_rad));
}

Eigen::Vector2d TiltFromMastDir(const Eigen::Vector3d& u) {
  const double lateral = u.head<2>().norm();
  if (lateral == 0.0) return Eigen::Vector2d::Zero();
  return std::atan2(lateral, u.z()) / lateral * u.head<2>();
}

Eigen::Matrix3d RotationFromAngles(const Eigen::Vector3d& angles_rad) {
  return (Eigen::AngleAxisd(angles_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angles_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d ReadingToMilliTesla(const std::array<int16_t, 3>& reading_lsb,
                                    const HallSensorOptions& options) {
  return Eigen::Vector3d(HallSensor::ToMilliTesla(reading_lsb[0], options),
                         HallSensor::ToMilliTesla(reading_lsb[1], options),
                         HallSensor::ToMilliTesla(reading_lsb[2], options));
}

// The fit's unknowns, scaled to O(1) around the nominal unit so one difference step and
// one damping suit all of them: 1 % scale, 0.1 mm offset, 10 mrad rotation, 0.1 mT offset.
constexpr int kNumCalibrationParameters = 10;
using CalibrationVector = Eigen::Matrix<double, kNumCalibrationParameters, 1>;
constexpr double kScaleUnit = 1e-2;
constexpr double kOffsetUnit_m = 1e-4;
constexpr double kRotationUnit_rad = 1e-2;
constexpr double kFieldOffsetUnit_mT = 0.1;

WhiskerCalibration CalibrationFromVector(const CalibrationVector& x) {
  WhiskerCalibration calibration;
  calibration.polarization_scale = 1.0 + kScaleUnit * x[0];
  calibration.sensor_offset_whisker_m = kOffsetUnit_m * x.segment<3>(1);
  calibration.sensor_rotation_rad = kRotationUnit_rad * x.segment<3>(4);
  calibration.field_offset_sensor_mT = kFieldOffsetUnit_mT * x.segment<3>(7);
  return calibration;
}

}  // namespace

Eigen::Vector3d MastDirFromDeflection(const Eigen::Vector2d& deflection_rad) {
  const double a = deflection_rad.x(), b = deflection_rad.y();
  return Eigen::Vector3d(std::sin(b), -std::sin(a) * std::cos(b), std::cos(a) * std::cos(b));
}

Eigen::Vector2d DeflectionFromMastDir(const Eigen::Vector3d& mast_dir_whisker) {
  const Eigen::Vector3d u = mast_dir_whisker.normalized();
  return Eigen::Vector2d(std::atan2(-u.y(), u.z()), std::asin(std::clamp(u.x(), -1.0, 1.0)));
}

HallUnitVariation WhiskerCalibration::ToVariation() const {
  HallUnitVariation variation;
  variation.polarization_scale = polarization_scale;
  variation.sensor_offset_whisker_m = sensor_offset_whisker_m;
  variation.R_whisker_sensor = RotationFromAngles(sensor_rotation_rad);
  variation.field_offset_sensor_mT = field_offset_sensor_mT;
  return variation;
}

bool CalibrationSweepOptions::IsValid(std::string* why) const {
  return RequireIn(max_inclination_rad, 0.0, 0.5 * kPi, "(0, pi/2)", "max_inclination_rad", why) &&
         RequireAtLeast(num_inclinations, 1, "num_inclinations", why) &&
         RequireAtLeast(num_azimuths, 1, "num_azimuths", why) &&
         RequireNotNegative(num_rest_samples, "num_rest_samples", why);
}

bool WhiskerInverseOptions::IsValid(std::string* why) const {
  return RequireAtLeast(max_iterations, 1, "max_iterations", why) &&
         RequireNotNegative(step_tolerance_rad, "step_tolerance_rad", why) &&
         RequirePositive(jacobian_step_rad, "jacobian_step_rad", why) &&
         RequireIn(max_inclination_rad, 0.0, kPi, "(0, pi)", "max_inclination_rad", why) &&
         RequirePositive(contact_threshold_sigmas, "contact_threshold_sigmas", why);
}

std::vector<CalibrationSample> SimulateCalibrationSweep(uint64_t seed, int whisker_index,
                                                        const HallUnitGeometry& geometry,
                                                        const HallSensorOptions& options,
                                                        const CalibrationSweepOptions& sweep) {
  ThrowUnlessValid(__func__, options);
  ThrowUnlessValid(std::string(__func__) + ": sweep", sweep);
  // Same unit as the run (DrawHallUnitVariation throws for a negative index), own noise.
  HallSensor sensor(geometry, DrawHallUnitVariation(seed, whisker_index, options), options,
                    SplitMix64(seed ^ kSweepNoiseSalt), whisker_index);
  std::vector<CalibrationSample> samples;
  const auto read_at = [&](const Eigen::Vector3d& mast_dir) {
    samples.push_back({DeflectionFromMastDir(mast_dir), sensor.Read(mast_dir)});
  };
  for (int i = 0; i < sweep.num_rest_samples; ++i) read_at(Eigen::Vector3d::UnitZ());
  for (int k = 1; k <= sweep.num_inclinations; ++k) {
    const double theta_rad = sweep.max_inclination_rad * k / sweep.num_inclinations;
    for (int j = 0; j < sweep.num_azimuths; ++j) {
      const double phi_rad = 2.0 * kPi * j / sweep.num_azimuths;
      read_at(MastDirFromTilt(theta_rad * Eigen::Vector2d(std::cos(phi_rad), std::sin(phi_rad))));
    }
  }
  return samples;
}

WhiskerCalibration FitWhiskerCalibration(const std::vector<CalibrationSample>& samples,
                                         const HallUnitGeometry& nominal,
                                         const HallSensorOptions& options) {
  ThrowUnlessValid(__func__, options);
  std::vector<Eigen::Vector3d> mast_dirs, measured_mT;
  for (const CalibrationSample& sample : samples) {
    const Eigen::Vector3d field_mT = ReadingToMilliTesla(sample.reading_lsb, options);
    if (field_mT.cwiseAbs().maxCoeff() >= options.linear_range_mT) continue;  // clipped
    mast_dirs.push_back(MastDirFromDeflection(sample.deflection_rad));
    measured_mT.push_back(field_mT);
  }
  const int num_residuals = 3 * static_cast<int>(mast_dirs.size());
  if (num_residuals < 12) {
    throw std::invalid_argument(std::string(__func__) + ": fewer than 4 unclipped samples");
  }

  const auto residuals = [&](const CalibrationVector& x) {
    const HallUnitVariation variation = CalibrationFromVector(x).ToVariation();
    Eigen::VectorXd r(num_residuals);
    for (size_t i = 0; i < mast_dirs.size(); ++i) {
      r.segment<3>(3 * static_cast<Eigen::Index>(i)) =
          FieldAtSensor_mT(nominal, variation, mast_dirs[i], options.use_dipole) - measured_mT[i];
    }
    return r;
  };

  // Levenberg-Marquardt with Marquardt's diagonal damping, from the nominal unit (x = 0).
  constexpr double kStep = 1e-4;  // central differences in scaled units
  CalibrationVector x = CalibrationVector::Zero();
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  bool converged = false;
  for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
    Eigen::MatrixXd J(num_residuals, kNumCalibrationParameters);
    for (int p = 0; p < kNumCalibrationParameters; ++p) {
      CalibrationVector plus = x, minus = x;
      plus[p] += kStep;
      minus[p] -= kStep;
      J.col(p) = (residuals(plus) - residuals(minus)) / (2.0 * kStep);
    }
    const Eigen::Matrix<double, kNumCalibrationParameters, kNumCalibrationParameters> JtJ =
        J.transpose() * J;
    const CalibrationVector gradient = J.transpose() * r;
    // Raise the damping until a step lowers the cost; none does at the minimum.
    converged = true;
    while (lambda < 1e12) {
      Eigen::Matrix<double, kNumCalibrationParameters, kNumCalibrationParameters> damped = JtJ;
      damped.diagonal() *= 1.0 + lambda;
      const CalibrationVector step = -damped.ldlt().solve(gradient);
      const Eigen::VectorXd r_new = residuals(x + step);
      const double cost_new = r_new.squaredNorm();
      if (cost_new < cost) {
        converged = cost - cost_new < 1e-12 * cost || step.norm() < 1e-10;
        x += step;
        r = r_new;
        cost = cost_new;
        lambda = std::max(lambda * 0.1, 1e-12);
        break;
      }
      lambda *= 10.0;
    }
  }
  WhiskerCalibration calibration = CalibrationFromVector(x);
  calibration.rms_residual_mT = std::sqrt(cost / num_residuals);
  return calibration;
}

WhiskerInverse::WhiskerInverse(const WhiskerCalibration& calibration, const HallUnitGeometry& geometry,
                               const HallSensorOptions& options, const WhiskerInverseOptions& inverse_options)
    : calibration_(calibration),
      variation_(calibration.ToVariation()),
      geometry_(geometry),
      options_(options),
      inverse_options_(inverse_options) {
  ThrowUnlessValid(__func__, options_);
  ThrowUnlessValid(std::string(__func__) + ": inverse_options", inverse_options_);
  // LUT of step 2 on the offset-free field in the whisker frame (what ClosedFormTilt sees).
  HallUnitVariation no_offset = variation_;
  no_offset.field_offset_sensor_mT.setZero();
  for (double theta_rad = 0.0; theta_rad <= inverse_options_.max_inclination_rad + 1e-12;
       theta_rad += kDegToRad) {
    const Eigen::Vector3d field_whisker_mT =
        variation_.R_whisker_sensor *
        FieldAtSensor_mT(geometry_, no_offset, MastDirFromTilt({theta_rad, 0.0}), options_.use_dipole);
    beta_lut_rad_.push_back(std::atan2(field_whisker_mT.head<2>().norm(), field_whisker_mT.z()));
  }
  // Lateral sensitivity at rest, averaged over the two tilt axes.
  const double h = inverse_options_.jacobian_step_rad;
  double sensitivity_mT_per_rad = 0.0;
  for (const Eigen::Vector2d& axis : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0)}) {
    sensitivity_mT_per_rad +=
        0.5 * (ModelField_mT(MastDirFromTilt(h * axis)) - ModelField_mT(MastDirFromTilt(-h * axis))).norm() /
        (2.0 * h);
  }
  const double step_mT = options_.lsb_mT * (options_.fast_8bit_readout ? kFastReadoutStepLsb : 1.0);
  const double reading_sigma_mT =
      std::sqrt(options_.noise_sigma_mT * options_.noise_sigma_mT + step_mT * step_mT / 12.0);
  contact_threshold_rad_ = inverse_options_.contact_threshold_sigmas * reading_sigma_mT / sensitivity_mT_per_rad;
}

Eigen::Vector3d WhiskerInverse::ModelField_mT(const Eigen::Vector3d& mast_dir_whisker) const {
  return FieldAtSensor_mT(geometry_, variation_, mast_dir_whisker, options_.use_dipole);
}

void WhiskerInverse::ZeroAtRest(const std::vector<std::array<int16_t, 3>>& rest_readings,
                                const Eigen::Vector2d& rest_deflection_rad) {
  if (rest_readings.empty()) throw std::invalid_argument(std::string(__func__) + ": no rest readings");
  Eigen::Vector3d mean_mT = Eigen::Vector3d::Zero();
  for (const auto& reading : rest_readings) mean_mT += ReadingToMilliTesla(reading, options_);
  mean_mT /= static_cast<double>(rest_readings.size());
  rest_dir_whisker_ = MastDirFromDeflection(rest_deflection_rad);
  variation_.field_offset_sensor_mT.setZero();  // the model field below without offset
  variation_.field_offset_sensor_mT = mean_mT - ModelField_mT(rest_dir_whisker_);
  calibration_.field_offset_sensor_mT = variation_.field_offset_sensor_mT;
}

Eigen::Vector2d WhiskerInverse::ClosedFormTilt(const Eigen::Vector3d& field_mT) const {
  // Undo offset and mounting rotation; the scale cancels in both angles.
  const Eigen::Vector3d field_whisker_mT =
      variation_.R_whisker_sensor * (field_mT - variation_.field_offset_sensor_mT);
  const Eigen::Vector3d rest_whisker_mT =
      variation_.R_whisker_sensor * (ModelField_mT(Eigen::Vector3d::UnitZ()) - variation_.field_offset_sensor_mT);
  // The lateral field opposes the tip (the magnet swings the other way), measured from the rest field.
  const Eigen::Vector2d delta_xy = field_whisker_mT.head<2>() - rest_whisker_mT.head<2>();
  const double phi_rad = std::atan2(-delta_xy.y(), -delta_xy.x());
  // beta grows monotonically with theta for the default unit (2.0 theta at small angles,
  // [derby2010] at J = 1.35 T); invert the LUT piecewise linearly, clamped to its range.
  const double beta_rad = std::atan2(field_whisker_mT.head<2>().norm(), field_whisker_mT.z());
  const auto upper = std::upper_bound(beta_lut_rad_.begin(), beta_lut_rad_.end(), beta_rad);
  double theta_rad;
  if (upper == beta_lut_rad_.begin()) {
    theta_rad = 0.0;
  } else if (upper == beta_lut_rad_.end()) {
    theta_rad = (static_cast<double>(beta_lut_rad_.size()) - 1.0) * kDegToRad;
  } else {
    const size_t k = static_cast<size_t>(upper - beta_lut_rad_.begin()) - 1;
    const double fraction = (beta_rad - beta_lut_rad_[k]) / (beta_lut_rad_[k + 1] - beta_lut_rad_[k]);
    theta_rad = (static_cast<double>(k) + fraction) * kDegToRad;
  }
  return theta_rad * Eigen::Vector2d(std::cos(phi_rad), std::sin(phi_rad));
}

WhiskerInverse::Deflection WhiskerInverse::Invert(const std::array<int16_t, 3>& reading_lsb,
                                                  const std::optional<Eigen::Vector2d>& warm_start_rad) const {
  const Eigen::Vector3d measured_mT = ReadingToMilliTesla(reading_lsb, options_);
  const auto clamp_tilt = [this](const Eigen::Vector2d& tilt_rad) -> Eigen::Vector2d {
    const double theta_rad = tilt_rad.norm();
    return theta_rad > inverse_options_.max_inclination_rad
               ? Eigen::Vector2d(tilt_rad * (inverse_options_.max_inclination_rad / theta_rad))
               : tilt_rad;
  };
  const auto residual = [&](const Eigen::Vector2d& tilt_rad) -> Eigen::Vector3d {
    return measured_mT - ModelField_mT(MastDirFromTilt(tilt_rad));
  };

  Eigen::Vector2d tilt_rad = clamp_tilt(warm_start_rad ? TiltFromMastDir(MastDirFromDeflection(*warm_start_rad))
                                                       : ClosedFormTilt(measured_mT));
  Eigen::Vector3d r = residual(tilt_rad);
  // Gauss-Newton (step 3, docs/whiskers.md): 3 equations, 2 unknowns.
  const double h = inverse_options_.jacobian_step_rad;
  for (int iteration = 0; iteration < inverse_options_.max_iterations; ++iteration) {
    Eigen::Matrix<double, 3, 2> J;  // d(model)/dt = -d(r)/dt
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector2d delta = Eigen::Vector2d::Zero();
      delta[axis] = h;
      J.col(axis) = (residual(tilt_rad - delta) - residual(tilt_rad + delta)) / (2.0 * h);
    }
    // Halve the Gauss-Newton step until it does not raise the residual.
    Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(J.transpose() * r);
    bool improved = false;
    for (int halving = 0; halving < 8; ++halving) {
      const Eigen::Vector2d candidate = clamp_tilt(tilt_rad + step);
      const Eigen::Vector3d r_candidate = residual(candidate);
      if (r_candidate.squaredNorm() <= r.squaredNorm()) {
        tilt_rad = candidate;
        r = r_candidate;
        improved = true;
        break;
      }
      step *= 0.5;
    }
    if (!improved || step.norm() < inverse_options_.step_tolerance_rad) break;
  }

  Deflection result;
  result.mast_dir_whisker = MastDirFromTilt(tilt_rad);
  result.deflection_rad = DeflectionFromMastDir(result.mast_dir_whisker);
  result.residual_norm_mT = r.norm();
  const double from_rest_rad = std::atan2(result.mast_dir_whisker.cross(rest_dir_whisker_).norm(),
                                          result.mast_dir_whisker.dot(rest_dir_whisker_));
  result.contact = from_rest_rad > contact_threshold_rad_;
  return result;
}

Eigen::Vector3d TipRobot(const WhiskerMount& mount, const Eigen::Vector3d& mast_dir_whisker) {
  return mount.T_robot_whisker * (mount.mast_length_m * mast_dir_whisker.normalized());
}

}  // namespace wb
