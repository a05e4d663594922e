#include "whisker_model/hall_sensor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {
namespace {

// Digital full scale of the 12-bit two's complement registers (Tlv493d.cpp concatResults).
constexpr long kInt12Min = -2048;
constexpr long kInt12Max = 2047;

uint64_t StreamIndex(const char* function, int whisker_index) {
  if (whisker_index < 0) {
    throw std::invalid_argument(std::string(function) + ": negative whisker index");
  }
  return static_cast<uint64_t>(whisker_index);
}

// RM3 fast readout: the I2C read refreshes only the upper byte of the 12-bit pattern
// (register 0, 1 or 2); the low nibble (registers 4, 5) is the one latched at begin().
int16_t WithLatchedLowNibble(int16_t code, uint16_t low_nibble) {
  const uint16_t pattern =
      static_cast<uint16_t>((static_cast<uint16_t>(code) & 0x0FF0u) | low_nibble);
  // Sign-extend the 12-bit pattern.
  return static_cast<int16_t>(pattern >= 0x0800u ? static_cast<int>(pattern) - 0x1000
                                                 : static_cast<int>(pattern));
}

}  // namespace

bool HallSensorOptions::IsValid(std::string* why) const {
  return RequireNotNegative(noise_sigma_mT, "noise_sigma_mT", why) &&
         RequirePositive(linear_range_mT, "linear_range_mT", why) &&
         RequirePositive(lsb_mT, "lsb_mT", why) &&
         RequireNotNegative(polarization_scale_sigma, "polarization_scale_sigma", why) &&
         RequireNotNegative(sensor_offset_sigma_m, "sensor_offset_sigma_m", why) &&
         RequireNotNegative(sensor_tilt_sigma_rad, "sensor_tilt_sigma_rad", why) &&
         RequireNotNegative(field_offset_sigma_mT, "field_offset_sigma_mT", why);
}

HallUnitVariation DrawHallUnitVariation(uint64_t seed, int whisker_index,
                                        const HallSensorOptions& options) {
  ThrowUnlessValid(__func__, options);
  RandomStream stream(seed, "hall/unit", StreamIndex(__func__, whisker_index));
  // Fixed draw order; changing it changes every unit of every dataset.
  HallUnitVariation variation;
  variation.polarization_scale = 1.0 + stream.Gaussian(0.0, options.polarization_scale_sigma);
  for (int axis = 0; axis < 3; ++axis) {
    variation.sensor_offset_whisker_m[axis] = stream.Gaussian(0.0, options.sensor_offset_sigma_m);
  }
  const double tilt_x_rad = stream.Gaussian(0.0, options.sensor_tilt_sigma_rad);
  const double tilt_y_rad = stream.Gaussian(0.0, options.sensor_tilt_sigma_rad);
  const double tilt_z_rad = stream.Gaussian(0.0, options.sensor_tilt_sigma_rad);
  variation.R_whisker_sensor = (Eigen::AngleAxisd(tilt_z_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(tilt_y_rad, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(tilt_x_rad, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  for (int axis = 0; axis < 3; ++axis) {
    variation.field_offset_sensor_mT[axis] = stream.Gaussian(0.0, options.field_offset_sigma_mT);
  }
  return variation;
}

Eigen::Vector3d FieldAtSensor_mT(const HallUnitGeometry& geometry,
                                 const HallUnitVariation& variation,
                                 const Eigen::Vector3d& mast_dir_whisker, bool use_dipole) {
  const double norm = mast_dir_whisker.norm();
  if (!(norm > 0.0 && std::isfinite(norm))) {
    throw std::invalid_argument(std::string(__func__) + ": mast direction must be non-zero");
  }
  const Eigen::Vector3d u_whisker = mast_dir_whisker / norm;
  const double a_m = geometry.pivot_to_magnet_centre_m;

  // Magnet pose (step 2 of the chain: 1 mast axis, 2 magnet pose, 3 field, 4 sensor
  // model): centre behind the pivot, axis along u.
  const Eigen::Vector3d p_magnet_whisker_m = -a_m * u_whisker;
  const Eigen::Vector3d p_sensor_whisker_m =
      Eigen::Vector3d(0.0, 0.0,
                      -(a_m + 0.5 * geometry.magnet.height_m + geometry.magnet_to_sensor_gap_m)) +
      variation.sensor_offset_whisker_m;

  // Field (step 3), r_m = R_m^T (r_s - c_m) and B_whisker = R_m B_magnet ([derby2010];
  // [magpylib: field_BH_cylinder.py, special_cel.py]). The magnet is axisymmetric, so R_m
  // may be any rotation taking z onto u; choosing its x axis towards the sensor puts the
  // sensor at (rho, 0, axial) in the magnet frame.
  const Eigen::Vector3d r_whisker_m = p_sensor_whisker_m - p_magnet_whisker_m;
  const double axial_m = u_whisker.dot(r_whisker_m);
  const Eigen::Vector3d radial_whisker_m = r_whisker_m - axial_m * u_whisker;
  const double rho_m = radial_whisker_m.norm();
  // On the axis the radial field is zero and its direction irrelevant.
  const Eigen::Vector3d radial_dir_whisker =
      rho_m > 0.0 ? Eigen::Vector3d(radial_whisker_m / rho_m) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d r_magnet_m(rho_m, 0.0, axial_m);
  const Eigen::Vector3d field_magnet_T = use_dipole ? DipoleFieldT(geometry.magnet, r_magnet_m)
                                                    : CylinderFieldT(geometry.magnet, r_magnet_m);
  const Eigen::Vector3d field_whisker_mT =
      1e3 * (field_magnet_T.x() * radial_dir_whisker + field_magnet_T.z() * u_whisker);

  // Sensor model (step 4): mounting rotation -> scale -> offset.
  const Eigen::Vector3d field_sensor_mT = variation.R_whisker_sensor.transpose() * field_whisker_mT;
  return variation.polarization_scale * field_sensor_mT + variation.field_offset_sensor_mT;
}

HallSensor::HallSensor(const HallUnitGeometry& geometry, const HallUnitVariation& variation,
                       const HallSensorOptions& options, uint64_t seed, int whisker_index)
    : geometry_(geometry),
      variation_(variation),
      options_(options),
      noise_(seed, "hall/noise", StreamIndex(__func__, whisker_index)) {
  ThrowUnlessValid(__func__, options_);
}

std::array<int16_t, 3> HallSensor::Read(const Eigen::Vector3d& mast_dir_whisker) {
  const Eigen::Vector3d field_sensor_mT =
      FieldAtSensor_mT(geometry_, variation_, mast_dir_whisker, options_.use_dipole);
  std::array<int16_t, 3> codes{};
  for (int axis = 0; axis < 3; ++axis) {
    // Noise is drawn for every axis of every read, so the stream advances identically
    // whether or not a value is later clipped.
    const double noisy_mT = field_sensor_mT[axis] + noise_.Gaussian(0.0, options_.noise_sigma_mT);
    const double clipped_mT =
        std::clamp(noisy_mT, -options_.linear_range_mT, options_.linear_range_mT);
    // The clamp to int12 matters only for a linear range beyond the digital full scale.
    codes[axis] = static_cast<int16_t>(
        std::clamp(std::lround(clipped_mT / options_.lsb_mT), kInt12Min, kInt12Max));
  }
  if (options_.fast_8bit_readout) {
    if (!low_nibbles_latched_) {
      for (int axis = 0; axis < 3; ++axis) {
        latched_low_nibbles_[axis] = static_cast<uint16_t>(codes[axis]) & 0x000Fu;
      }
      low_nibbles_latched_ = true;
    } else {
      for (int axis = 0; axis < 3; ++axis) {
        codes[axis] = WithLatchedLowNibble(codes[axis], latched_low_nibbles_[axis]);
      }
    }
  }
  return codes;
}

double HallSensor::ToMilliTesla(int16_t lsb, const HallSensorOptions& options) {
  return static_cast<double>(lsb) * options.lsb_mT;
}

}  // namespace wb
