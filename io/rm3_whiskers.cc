#include "io/rm3_whiskers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_rules.h"

namespace wb {

Rm3Representation ParseRm3Representation(const std::string& name) {
  if (name == "spherical") return Rm3Representation::kSpherical;
  if (name == "cartesian") return Rm3Representation::kCartesian;
  throw std::invalid_argument("unknown RM3 whisker representation '" + name + "'; expected spherical or cartesian");
}

std::string Rm3RepresentationName(Rm3Representation representation) {
  return representation == Rm3Representation::kSpherical ? "Spherical" : "Cartesian";
}

bool Rm3WhiskersRateIsValid(double sensor_rate_hz, std::string* why) {
  const double frames_per_period = sensor_rate_hz * (kRm3WhiskersPeriodNs * 1e-9);
  return Require(frames_per_period >= 1.0 && std::abs(frames_per_period - std::round(frames_per_period)) <= 1e-9,
                 "sensor_rate_hz must be a multiple of 20 Hz, so that frames fall on the RM3 driver's 50 ms "
                 "/whiskers steps (e.g. 20, 100 or 200 Hz), got " +
                     NumberText(sensor_rate_hz),
                 why);
}

std::array<float, 3> Rm3WhiskerValues(const std::array<int16_t, 3>& reading_lsb, Rm3Representation representation) {
  constexpr double kDegPerRad = 180.0 / M_PI;
  const double x = reading_lsb[0], y = reading_lsb[1], z = reading_lsb[2];
  if (representation == Rm3Representation::kSpherical) {
    // The driver's sign flip tests the third value, here |B| >= 0: it never applies.
    return {static_cast<float>(std::atan2(y, x) * kDegPerRad),
            static_cast<float>(std::atan2(z, std::hypot(x, y)) * kDegPerRad),
            static_cast<float>(kRm3MilliTeslaPerLsb * std::sqrt(x * x + y * y + z * z))};
  }
  // "results are according to sensor reference frame if the third value is non-negative".
  const double sign = z < 0 ? -1.0 : 1.0;
  return {static_cast<float>(sign * x * kRm3MilliTeslaPerLsb), static_cast<float>(sign * y * kRm3MilliTeslaPerLsb),
          static_cast<float>(sign * z * kRm3MilliTeslaPerLsb)};
}

std::array<int16_t, 3> Rm3ReadingFromValues(const std::array<float, 3>& values, Rm3Representation representation) {
  constexpr double kRadPerDeg = M_PI / 180.0;
  std::array<double, 3> field_mT{values[0], values[1], values[2]};
  if (representation == Rm3Representation::kSpherical) {
    const double azimuth_rad = values[0] * kRadPerDeg, elevation_rad = values[1] * kRadPerDeg;
    const double magnitude_mT = values[2];
    field_mT = {magnitude_mT * std::cos(elevation_rad) * std::cos(azimuth_rad),
                magnitude_mT * std::cos(elevation_rad) * std::sin(azimuth_rad),
                magnitude_mT * std::sin(elevation_rad)};
  }
  std::array<int16_t, 3> reading_lsb{};
  for (size_t a = 0; a < 3; ++a) {
    const double lsb = std::clamp(std::round(field_mT[a] / kRm3MilliTeslaPerLsb), -32768.0, 32767.0);
    reading_lsb[a] = static_cast<int16_t>(lsb);
  }
  return reading_lsb;
}

std::array<int16_t, 3> Rm3UnfoldCartesian(const std::array<int16_t, 3>& reported_lsb,
                                         const std::array<int16_t, 3>& previous_lsb) {
  int64_t to_reported = 0, to_negated = 0;  // squared distances in LSB^2, exact
  for (size_t a = 0; a < 3; ++a) {
    const int64_t reported = reported_lsb[a], previous = previous_lsb[a];
    to_reported += (reported - previous) * (reported - previous);
    to_negated += (reported + previous) * (reported + previous);
  }
  if (to_reported <= to_negated) return reported_lsb;
  return {static_cast<int16_t>(-reported_lsb[0]), static_cast<int16_t>(-reported_lsb[1]),
          static_cast<int16_t>(-reported_lsb[2])};
}

Rm3WhiskerArrayBuilder::Rm3WhiskerArrayBuilder(Rm3Representation representation)
    : representation_(representation) {}

ros::WhiskerArray Rm3WhiskerArrayBuilder::Build(const ros::Time& stamp,
                                                const std::array<std::array<int16_t, 3>, kNumWhiskers>& readings_lsb) {
  ros::WhiskerArray message;
  message.header = {stamp, ""};
  message.num_mux = kNumArrays;
  message.num_sensors = kWhiskersPerArray;
  message.representation = Rm3RepresentationName(representation_);
  for (int i = 0; i < kNumWhiskers; ++i) {
    const std::array<int16_t, 3>& reading = readings_lsb[i];
    const bool zero = reading[0] == 0 && reading[1] == 0 && reading[2] == 0;
    zero_reads_[i] = zero ? std::min(zero_reads_[i] + 1, kRm3ZeroReadsToError) : 0;
    ros::Whisker whisker;
    whisker.pos.row_num = static_cast<uint8_t>(ArrayOf(i));
    whisker.pos.col_num = static_cast<uint8_t>(ColumnOf(i));
    whisker.pos.offset_y = ArrayOf(i) % 2 != 0 ? -0.5f : 0.0f;  // the driver's constant, not our geometry
    whisker.has_error = zero_reads_[i] >= kRm3ZeroReadsToError;
    const std::array<float, 3> values = Rm3WhiskerValues(reading, representation_);
    whisker.x = values[0];
    whisker.y = values[1];
    whisker.z = values[2];
    message.whiskers.push_back(whisker);
  }
  return message;
}

}  // namespace wb
