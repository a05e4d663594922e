#pragma once

// The RM3 driver's own whisker message, robominer_msgs/msg/WhiskerArray on /whiskers, made from the
// bench's raw TLV493D readings as the driver would publish them [rm3-ros: robominer_drivers/
// src/Whiskers_MUX_node.cpp, src/tlv493d_lib/Tlv493d.cpp, include/Tlv493d_conf.h]; docs/dataset.md.
//
// Grid: the driver reads 8 multiplexers of 8 sensors, row = multiplexer, col = sensor, in that
// order. Neither the driver nor the Gazebo model says which multiplexer serves which array, so
// row = array and col = column of whisker_layout.h is our assumption: message entry i is whisker i.

#include <array>
#include <cstdint>
#include <string>

#include "io/ros_messages.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

// The driver's SensorGrid representations [rm3-ros: Whiskers_MUX_node.cpp, main(): Spherical].
enum class Rm3Representation { kSpherical, kCartesian };

// "spherical" or "cartesian" (the command line's spelling); throws std::invalid_argument otherwise.
Rm3Representation ParseRm3Representation(const std::string& name);
// The driver's WhiskerArray::representation text: "Spherical" or "Cartesian".
std::string Rm3RepresentationName(Rm3Representation representation);

// The driver publishes every 50 ms (PUBLISH_INTERVAL [rm3-ros: include/Whiskers_MUX_node.h]).
inline constexpr int64_t kRm3WhiskersPeriodNs = 50'000'000;
// The driver's field per LSB, whatever the readout (TLV493D_B_MULT [rm3-ros: include/Tlv493d_conf.h]).
inline constexpr double kRm3MilliTeslaPerLsb = 0.098;
// Consecutive all-zero reads after which the driver flags a sensor (MAX_READS_ZEROS, same file).
inline constexpr int kRm3ZeroReadsToError = 5;

// True if frames at 'sensor_rate_hz' fall on every 50 ms step of the driver (a multiple of 20 Hz);
// otherwise false, with the rule in *why (when why is not null).
bool Rm3WhiskersRateIsValid(double sensor_rate_hz, std::string* why);

// One raw reading (LSB) as the driver's x, y, z [rm3-ros: Whiskers_MUX_node.cpp,
// HallSensor::read; Tlv493d.cpp, getAzimuth, getPolar, getAmount]:
//   Spherical: x = atan2(Y, X) [deg]; y = atan2(Z, sqrt(X^2 + Y^2)) [deg], the elevation above the
//              sensor's xy plane; z = |B| [mT].
//   Cartesian: the field components [mT], all three negated when z < 0.
std::array<float, 3> Rm3WhiskerValues(const std::array<int16_t, 3>& reading_lsb, Rm3Representation representation);

// The raw reading (LSB, rounded, within int16) that the driver's x, y, z stand for: the inverse of
// Rm3WhiskerValues. Exact for Spherical up to float32 rounding (well under half an LSB). Cartesian
// values come back as reported, i.e. negated where the field's z was < 0 (a strongly deflected
// mast: 2.5 % of the line track's readings); Rm3UnfoldCartesian undoes that.
std::array<int16_t, 3> Rm3ReadingFromValues(const std::array<float, 3>& values, Rm3Representation representation);

// Of a Cartesian reading as reported (z >= 0) and its negation, the one nearer the unit's previous
// reading: the field moves little in the driver's 50 ms, and where z changes sign x and y are large,
// so the two candidates lie far apart. A unit's first reading is at rest, where z > 0.
std::array<int16_t, 3> Rm3UnfoldCartesian(const std::array<int16_t, 3>& reported_lsb,
                                         const std::array<int16_t, 3>& previous_lsb);

// Builds one WhiskerArray per driver cycle and keeps the driver's per-sensor error state.
class Rm3WhiskerArrayBuilder {
 public:
  explicit Rm3WhiskerArrayBuilder(Rm3Representation representation);

  // The message for one cycle's readings (whisker index order), header.frame_id empty as the
  // driver's. has_error: the sensor read all zeros kRm3ZeroReadsToError cycles running, until
  // it reads anything else (the driver's rule; a simulated unit never fails to answer).
  ros::WhiskerArray Build(const ros::Time& stamp,
                          const std::array<std::array<int16_t, 3>, kNumWhiskers>& readings_lsb);

 private:
  Rm3Representation representation_;
  std::array<int, kNumWhiskers> zero_reads_{};
};

}  // namespace wb
