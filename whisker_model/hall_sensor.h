#pragma once

// Forward model of one whisker unit's sensor chain: mast direction -> magnet pose ->
// field at the TLV493D-A1B6 -> raw 12-bit readings as the RM3 driver sees them
// ([derby2010]; [magpylib: field_BH_cylinder.py, field_BH_dipole.py];
// [tlv493d-lib: README.md, Tlv493d.h, Tlv493d_conf.h]; docs/whiskers.md).
//
// Whisker frame: origin at the mast's hinge pivot, z along the mast at rest, from the
// pivot towards the tip. The magnet sits at the mast's lower end behind the pivot:
// centre c = -a u for the mast direction u, magnetisation along +u. The sensor sits on
// the rest axis below the magnet's lower face, nominally at (0, 0, -(a + H/2 + gap)),
// its axes parallel to the whisker frame (its z points towards the magnet).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "common/random.h"
#include "whisker_model/magnet_field.h"

namespace wb {

// Nominal design of a unit. Defaults: the 2 x 2 mm magnet, 2.0 mm gap, a = 3 mm design (exact
// cylinder field [derby2010] at J = 1.35 T: 51.1 mT at rest, (Bx, Bz) = (-15.4, 42.3) mT at 10 degrees),
// which stays inside the +-130 mT linear range over the whole deflection range.
struct HallUnitGeometry {
  CylinderMagnet magnet;
  double pivot_to_magnet_centre_m = 3e-3;  // a
  double magnet_to_sensor_gap_m = 2e-3;    // magnet's lower face to the sensor at rest
};

// Manufacturing spread of one unit, drawn once per unit (DrawHallUnitVariation). The
// default-constructed value is the nominal unit.
struct HallUnitVariation {
  // Field scale 1 + eps: polarisation spread of the magnet, which for a linear field is
  // indistinguishable from a sensor gain error (the gain step of the forward chain, docs/whiskers.md).
  double polarization_scale = 1.0;
  // Sensing element displaced from its nominal position, in the whisker frame.
  Eigen::Vector3d sensor_offset_whisker_m = Eigen::Vector3d::Zero();
  // Sensor mounting rotation: columns are the sensor axes in the whisker frame.
  Eigen::Matrix3d R_whisker_sensor = Eigen::Matrix3d::Identity();
  // Additive field offset of the sensor, in the sensor frame.
  Eigen::Vector3d field_offset_sensor_mT = Eigen::Vector3d::Zero();
};

struct HallSensorOptions {
  // Noise per axis: "~0.1 mT" [tlv493d-lib: issues #11, #13].
  double noise_sigma_mT = 0.1;
  // Linear range per axis, readings are clipped to it ([tlv493d-lib: README.md]).
  double linear_range_mT = 130.0;
  // 12-bit two's complement, 0.098 mT/LSB ([tlv493d-lib: Tlv493d_conf.h, TLV493D_B_MULT]).
  double lsb_mT = 0.098;
  // RM3 reads in FASTMODE with TLV493D_ACCELERATE_READOUT: only the upper 8 bits of each
  // axis refresh, the low nibbles keep the values of the initialising full read, so the
  // effective step is 16 LSB = 1.568 mT ([rm3-ros: tlv493d_lib/Tlv493d.cpp]).
  bool fast_8bit_readout = false;
  // Evaluate the point-dipole instead of the exact cylinder (cross-check model).
  bool use_dipole = false;

  // Spread of the units, from the error sources listed in magpylib's tutorial
  // [magpylib: examples_tutorial_modeling_magnets.md]: "polarisation +- a
  // few %", "element offset 10-100 um", "axis +- a few degrees"; the sigmas sit inside
  // those ranges.
  double polarization_scale_sigma = 0.02;
  double sensor_offset_sigma_m = 50e-6;                 // per axis
  double sensor_tilt_sigma_rad = 0.017453292519943295;  // 1 degree, per axis
  // Sensor field offset per axis. [unverified] The sources give no offset figure; 0.2 mT
  // (2 LSB) is an assumption. RM3 zeroes it out with its rest bias
  // [rm3-ros: whisker_helpers.py, pathfinder_parameters.yaml].
  double field_offset_sigma_mT = 0.2;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// The manufacturing spread of unit 'whisker_index', a deterministic function of
// ('seed', 'whisker_index'), drawn from its own stream RandomStream(seed, "hall/unit",
// whisker_index). The tilt is Rz * Ry * Rx with each angle ~ N(0, sensor_tilt_sigma_rad).
// Throws std::invalid_argument for invalid options or a negative index.
HallUnitVariation DrawHallUnitVariation(uint64_t seed, int whisker_index,
                                        const HallSensorOptions& options);

// Noiseless field (mT) in the frame of the unit's sensor for the mast direction
// 'mast_dir_whisker' (normalised here; (0, 0, 1) at rest). Forward chain (docs/whiskers.md):
// magnet pose c = -a u -> cylinder (or dipole) field at the displaced sensor -> mounting
// rotation -> scale (1 + eps) -> field offset. Throws std::invalid_argument for a zero
// or non-finite direction and if the sensor ends up inside the magnet.
Eigen::Vector3d FieldAtSensor_mT(const HallUnitGeometry& geometry,
                                 const HallUnitVariation& variation,
                                 const Eigen::Vector3d& mast_dir_whisker, bool use_dipole);

// One unit's TLV493D as the RM3 driver reads it. Holds the noise stream
// RandomStream(seed, "hall/noise", whisker_index), so units draw independent noise and
// a run repeats exactly for the same seed and call sequence.
class HallSensor {
 public:
  // Throws std::invalid_argument for invalid options or a negative index.
  HallSensor(const HallUnitGeometry& geometry, const HallUnitVariation& variation,
             const HallSensorOptions& options, uint64_t seed, int whisker_index);

  // Raw (Bx, By, Bz) in LSB for the mast direction 'mast_dir_whisker': field -> + noise
  // N(0, noise_sigma_mT) per axis -> clip to +-linear_range_mT -> round(B / lsb_mT),
  // limited to the int12 range [-2048, 2047] -> optional fast 8-bit readout. In fast mode
  // the first call stands for the driver's begin(): a full 12-bit read whose low nibbles
  // every later call keeps.
  std::array<int16_t, 3> Read(const Eigen::Vector3d& mast_dir_whisker);

  // A raw reading in mT, as the driver's getX()/getY()/getZ().
  static double ToMilliTesla(int16_t lsb, const HallSensorOptions& options);

 private:
  HallUnitGeometry geometry_;
  HallUnitVariation variation_;
  HallSensorOptions options_;
  RandomStream noise_;
  bool low_nibbles_latched_ = false;
  std::array<uint16_t, 3> latched_low_nibbles_{};
};

}  // namespace wb
