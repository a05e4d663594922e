#include "whisker_model/hall_sensor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kSeed = 20240611;

// Mast direction tilted by 'deg' from the rest axis towards +x (the tip moves to +x).
Eigen::Vector3d TiltedTowardsX(double deg) {
  const double rad = deg * kPi / 180.0;
  return Eigen::Vector3d(std::sin(rad), 0.0, std::cos(rad));
}

const Eigen::Vector3d kRest = Eigen::Vector3d::UnitZ();

// The saturating case (cylinder field [derby2010], J = 1.35 T): 3 x 2 mm magnet, 1.5 mm gap, a = 3 mm, 143 mT.
HallUnitGeometry SaturatingGeometry() {
  HallUnitGeometry geometry;
  geometry.magnet.diameter_m = 3e-3;
  geometry.magnet_to_sensor_gap_m = 1.5e-3;
  return geometry;
}

struct Stats {
  double mean = 0.0;
  double stddev = 0.0;
};

Stats ComputeStats(const std::vector<double>& values) {
  Stats stats;
  for (double v : values) stats.mean += v;
  const double count = static_cast<double>(values.size());
  stats.mean /= count;
  for (double v : values) stats.stddev += (v - stats.mean) * (v - stats.mean);
  stats.stddev = std::sqrt(stats.stddev / (count - 1.0));
  return stats;
}

TEST(FieldAtSensor, RestFieldOfTheDefaultUnitMatchesTheWorkedNumbers) {
  // Cylinder field [derby2010] at J = 1.35 T, 2 x 2 mm, 2.0 mm, 3 mm: 51.1 mT cylinder / 50.0 mT dipole.
  const HallUnitGeometry geometry;
  const HallUnitVariation nominal;
  const Eigen::Vector3d cylinder_mT = FieldAtSensor_mT(geometry, nominal, kRest, false);
  const Eigen::Vector3d dipole_mT = FieldAtSensor_mT(geometry, nominal, kRest, true);
  EXPECT_NEAR(cylinder_mT.z(), 51.1, 0.05);
  EXPECT_NEAR(dipole_mT.z(), 50.0, 0.05);
  EXPECT_NEAR(cylinder_mT.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(dipole_mT.head<2>().norm(), 0.0, 1e-12);
}

TEST(FieldAtSensor, TiltingTheTipTowardsPlusXGivesNegativeBx) {
  // Cylinder field [derby2010] at J = 1.35 T: 10 deg -> (-15.4, 42.3) mT, 20 deg -> (-20.2, 23.9) mT; the lateral
  // field opposes the tip direction because the magnet swings the other way.
  const HallUnitGeometry geometry;
  const HallUnitVariation nominal;
  const Eigen::Vector3d ten_mT = FieldAtSensor_mT(geometry, nominal, TiltedTowardsX(10.0), false);
  EXPECT_NEAR(ten_mT.x(), -15.4, 0.2);
  EXPECT_NEAR(ten_mT.y(), 0.0, 1e-12);
  EXPECT_NEAR(ten_mT.z(), 42.3, 0.2);
  const Eigen::Vector3d twenty_mT =
      FieldAtSensor_mT(geometry, nominal, TiltedTowardsX(20.0), false);
  EXPECT_NEAR(twenty_mT.x(), -20.2, 0.2);
  EXPECT_NEAR(twenty_mT.z(), 23.9, 0.2);
  // The same holds about the other axis: tip towards +y -> negative By.
  const Eigen::Vector3d towards_y(0.0, std::sin(10.0 * kPi / 180.0), std::cos(10.0 * kPi / 180.0));
  const Eigen::Vector3d y_mT = FieldAtSensor_mT(geometry, nominal, towards_y, false);
  EXPECT_NEAR(y_mT.y(), ten_mT.x(), 1e-9);
  EXPECT_NEAR(y_mT.x(), 0.0, 1e-12);
}

TEST(FieldAtSensor, AppliesRotationThenScaleThenOffset) {
  const HallUnitGeometry geometry;
  const Eigen::Vector3d whisker_mT =
      FieldAtSensor_mT(geometry, HallUnitVariation{}, TiltedTowardsX(10.0), false);
  HallUnitVariation variation;
  // Sensor turned 90 deg about z: its x axis is the whisker's y, its y the whisker's -x.
  variation.R_whisker_sensor =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  variation.polarization_scale = 1.1;
  variation.field_offset_sensor_mT = Eigen::Vector3d(1.0, 2.0, 3.0);
  const Eigen::Vector3d expected_mT =
      1.1 * Eigen::Vector3d(whisker_mT.y(), -whisker_mT.x(), whisker_mT.z()) +
      Eigen::Vector3d(1.0, 2.0, 3.0);
  const Eigen::Vector3d sensor_mT =
      FieldAtSensor_mT(geometry, variation, TiltedTowardsX(10.0), false);
  EXPECT_LT((sensor_mT - expected_mT).norm(), 1e-9);
}

TEST(FieldAtSensor, SensorOffsetMovesTheSensingPoint) {
  // Moving the sensor 0.5 mm towards the magnet is the same as a 0.5 mm smaller gap.
  HallUnitGeometry geometry;
  HallUnitVariation closer;
  closer.sensor_offset_whisker_m = Eigen::Vector3d(0.0, 0.0, 0.5e-3);
  const Eigen::Vector3d offset_mT = FieldAtSensor_mT(geometry, closer, TiltedTowardsX(7.0), false);
  geometry.magnet_to_sensor_gap_m -= 0.5e-3;
  const Eigen::Vector3d smaller_gap_mT =
      FieldAtSensor_mT(geometry, HallUnitVariation{}, TiltedTowardsX(7.0), false);
  EXPECT_LT((offset_mT - smaller_gap_mT).norm(), 1e-9);
}

TEST(HallSensor, ClipsAtTheLinearRange) {
  HallUnitGeometry geometry = SaturatingGeometry();
  ASSERT_NEAR(FieldAtSensor_mT(geometry, HallUnitVariation{}, kRest, false).z(), 143.0, 0.5);
  const HallSensorOptions options;  // +-130 mT, noise 0.1 mT
  const int16_t full_scale = static_cast<int16_t>(std::lround(130.0 / options.lsb_mT));  // 1327
  HallSensor positive(geometry, HallUnitVariation{}, options, kSeed, 0);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(positive.Read(kRest)[2], full_scale);
  geometry.magnet.polarization_T = -geometry.magnet.polarization_T;
  HallSensor negative(geometry, HallUnitVariation{}, options, kSeed, 0);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(negative.Read(kRest)[2], -full_scale);
}

TEST(HallSensor, ReadingIsTheFieldRoundedToTheNearestLsb) {
  const HallUnitGeometry geometry;
  HallSensorOptions options;
  options.noise_sigma_mT = 0.0;
  HallSensor sensor(geometry, HallUnitVariation{}, options, kSeed, 0);
  EXPECT_DOUBLE_EQ(HallSensor::ToMilliTesla(1, options), 0.098);
  for (double deg = 0.0; deg <= 30.0; deg += 0.37) {
    const Eigen::Vector3d mast_dir = TiltedTowardsX(deg);
    const Eigen::Vector3d field_mT =
        FieldAtSensor_mT(geometry, HallUnitVariation{}, mast_dir, false);
    const std::array<int16_t, 3> lsb = sensor.Read(mast_dir);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(lsb[axis], std::lround(field_mT[axis] / 0.098)) << deg << " deg, axis " << axis;
      EXPECT_LE(std::abs(HallSensor::ToMilliTesla(lsb[axis], options) - field_mT[axis]),
                0.049 + 1e-12);
    }
  }
}

TEST(HallSensor, NoiseHasTheSpecifiedStandardDeviation) {
  const HallUnitGeometry geometry;
  const HallSensorOptions options;
  HallSensor sensor(geometry, HallUnitVariation{}, options, kSeed, 3);
  const Eigen::Vector3d field_mT = FieldAtSensor_mT(geometry, HallUnitVariation{}, kRest, false);
  std::vector<std::vector<double>> readings_mT(3);
  for (int i = 0; i < 20000; ++i) {
    const std::array<int16_t, 3> lsb = sensor.Read(kRest);
    for (int axis = 0; axis < 3; ++axis) {
      readings_mT[axis].push_back(HallSensor::ToMilliTesla(lsb[axis], options));
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    const Stats stats = ComputeStats(readings_mT[axis]);
    // Quantisation adds lsb^2 / 12, i.e. 0.104 instead of 0.100 mT.
    EXPECT_NEAR(stats.stddev, 0.1, 0.01) << "axis " << axis;
    EXPECT_NEAR(stats.mean, field_mT[axis], 0.01) << "axis " << axis;
  }
}

std::vector<std::array<int16_t, 3>> ReadSequence(uint64_t seed, int whisker_index, int count,
                                                 const HallSensorOptions& options = {}) {
  HallSensor sensor(HallUnitGeometry{}, HallUnitVariation{}, options, seed, whisker_index);
  std::vector<std::array<int16_t, 3>> sequence;
  for (int i = 0; i < count; ++i) sequence.push_back(sensor.Read(TiltedTowardsX(0.1 * i)));
  return sequence;
}

TEST(HallSensor, SameSeedRepeatsTheSequenceAndAnotherSeedChangesIt) {
  EXPECT_EQ(ReadSequence(kSeed, 5, 200), ReadSequence(kSeed, 5, 200));
  EXPECT_NE(ReadSequence(kSeed, 5, 200), ReadSequence(kSeed + 1, 5, 200));
}

TEST(HallSensor, DifferentWhiskersDrawIndependentNoise) {
  constexpr int kReads = 20000;
  HallSensor first(HallUnitGeometry{}, HallUnitVariation{}, HallSensorOptions{}, kSeed, 0);
  HallSensor second(HallUnitGeometry{}, HallUnitVariation{}, HallSensorOptions{}, kSeed, 1);
  std::vector<double> a, b;
  for (int i = 0; i < kReads; ++i) {
    a.push_back(first.Read(kRest)[0]);
    b.push_back(second.Read(kRest)[0]);
  }
  ASSERT_NE(a, b);
  const Stats sa = ComputeStats(a), sb = ComputeStats(b);
  double covariance = 0.0;
  for (int i = 0; i < kReads; ++i) covariance += (a[i] - sa.mean) * (b[i] - sb.mean);
  const double correlation = covariance / (kReads - 1) / (sa.stddev * sb.stddev);
  EXPECT_LT(std::abs(correlation), 0.03);  // 4 sigma of 1/sqrt(kReads)
}

TEST(HallSensor, FastReadoutKeepsTheLowNibbleOfTheInitRead) {
  HallSensorOptions fast_options;
  fast_options.fast_8bit_readout = true;
  const auto full = ReadSequence(kSeed, 2, 300);
  const auto fast = ReadSequence(kSeed, 2, 300, fast_options);
  // Same noise stream: the first (init) read is the full 12-bit one.
  EXPECT_EQ(fast[0], full[0]);
  int changed = 0;
  for (size_t i = 1; i < full.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      const uint16_t full_bits = static_cast<uint16_t>(full[i][axis]) & 0x0FFFu;
      const uint16_t fast_bits = static_cast<uint16_t>(fast[i][axis]) & 0x0FFFu;
      EXPECT_EQ(fast_bits & 0x0FF0u, full_bits & 0x0FF0u) << "read " << i << ", axis " << axis;
      EXPECT_EQ(fast_bits & 0x000Fu, static_cast<uint16_t>(full[0][axis]) & 0x000Fu)
          << "read " << i << ", axis " << axis;
      // Effective step of 16 LSB = 1.568 mT between any two fast readings.
      EXPECT_EQ((fast[i][axis] - fast[0][axis]) % 16, 0);
      changed += fast[i][axis] != full[i][axis];
    }
  }
  EXPECT_GT(changed, 0);
}

TEST(DrawHallUnitVariation, IsDeterministicPerSeedAndIndex) {
  const HallSensorOptions options;
  const HallUnitVariation a = DrawHallUnitVariation(kSeed, 7, options);
  const HallUnitVariation again = DrawHallUnitVariation(kSeed, 7, options);
  const HallUnitVariation other_index = DrawHallUnitVariation(kSeed, 8, options);
  const HallUnitVariation other_seed = DrawHallUnitVariation(kSeed + 1, 7, options);
  EXPECT_EQ(a.polarization_scale, again.polarization_scale);
  EXPECT_EQ(a.sensor_offset_whisker_m, again.sensor_offset_whisker_m);
  EXPECT_EQ(a.R_whisker_sensor, again.R_whisker_sensor);
  EXPECT_EQ(a.field_offset_sensor_mT, again.field_offset_sensor_mT);
  for (const HallUnitVariation& b : {other_index, other_seed}) {
    EXPECT_NE(a.polarization_scale, b.polarization_scale);
    EXPECT_NE(a.sensor_offset_whisker_m, b.sensor_offset_whisker_m);
    EXPECT_NE(a.R_whisker_sensor, b.R_whisker_sensor);
    EXPECT_NE(a.field_offset_sensor_mT, b.field_offset_sensor_mT);
  }
}

TEST(DrawHallUnitVariation, SpreadMatchesTheConfiguredSigmas) {
  const HallSensorOptions options;
  std::vector<double> scale, offset_m, tilt_rad, field_offset_mT;
  for (int index = 0; index < 4000; ++index) {
    const HallUnitVariation v = DrawHallUnitVariation(kSeed, index, options);
    scale.push_back(v.polarization_scale);
    offset_m.push_back(v.sensor_offset_whisker_m.y());
    tilt_rad.push_back(v.R_whisker_sensor(2, 1));  // ~ the angle about x for small tilts
    field_offset_mT.push_back(v.field_offset_sensor_mT.z());
    EXPECT_NEAR(v.R_whisker_sensor.determinant(), 1.0, 1e-12);
  }
  EXPECT_NEAR(ComputeStats(scale).mean, 1.0, 0.002);
  EXPECT_NEAR(ComputeStats(scale).stddev, options.polarization_scale_sigma, 0.002);
  EXPECT_NEAR(ComputeStats(offset_m).stddev, options.sensor_offset_sigma_m, 5e-6);
  EXPECT_NEAR(ComputeStats(tilt_rad).stddev, options.sensor_tilt_sigma_rad,
              0.1 * options.sensor_tilt_sigma_rad);
  EXPECT_NEAR(ComputeStats(field_offset_mT).stddev, options.field_offset_sigma_mT, 0.02);
}

TEST(HallSensorOptions, RejectsOutOfRangeValues) {
  HallSensorOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.lsb_mT = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("lsb_mT"), std::string::npos);
  EXPECT_THROW(HallSensor(HallUnitGeometry{}, HallUnitVariation{}, options, kSeed, 0),
               std::invalid_argument);
  options = HallSensorOptions{};
  options.noise_sigma_mT = -0.1;
  EXPECT_THROW(DrawHallUnitVariation(kSeed, 0, options), std::invalid_argument);
  EXPECT_THROW(DrawHallUnitVariation(kSeed, -1, HallSensorOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
