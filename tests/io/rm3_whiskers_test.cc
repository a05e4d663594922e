// The RM3 driver's /whiskers from raw readings: its two representations on known readings, its grid
// and error rule, and the sensor rates that fall on its 50 ms cycle [rm3-ros: Whiskers_MUX_node.cpp,
// Tlv493d.cpp].

#include "io/rm3_whiskers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace wb {
namespace {

using Readings = std::array<std::array<int16_t, 3>, kNumWhiskers>;

// float32 results of double arithmetic: equal to within a float's rounding.
void ExpectValues(const std::array<float, 3>& actual, double x, double y, double z) {
  EXPECT_FLOAT_EQ(actual[0], static_cast<float>(x));
  EXPECT_FLOAT_EQ(actual[1], static_cast<float>(y));
  EXPECT_FLOAT_EQ(actual[2], static_cast<float>(z));
}

TEST(Rm3WhiskerValuesTest, SphericalOfAFieldAlongTheSensorsZAxisIsElevation90DegreesAndItsMagnitudeInMilliTesla) {
  ExpectValues(Rm3WhiskerValues({0, 0, 100}, Rm3Representation::kSpherical), 0.0, 90.0, 9.8);
}

TEST(Rm3WhiskerValuesTest, SphericalGivesTheAzimuthFromXAndTheElevationAboveTheXyPlaneInDegrees) {
  ExpectValues(Rm3WhiskerValues({100, 100, 0}, Rm3Representation::kSpherical), 45.0, 0.0,
               0.098 * 100 * std::sqrt(2.0));
  ExpectValues(Rm3WhiskerValues({0, -50, 0}, Rm3Representation::kSpherical), -90.0, 0.0, 4.9);
}

TEST(Rm3WhiskerValuesTest, SphericalIsNotFlippedWhenZIsNegative) {
  // The driver's flip tests its third value, the magnitude, which is never negative.
  ExpectValues(Rm3WhiskerValues({-100, 0, -100}, Rm3Representation::kSpherical), 180.0, -45.0,
               0.098 * 100 * std::sqrt(2.0));
}

TEST(Rm3WhiskerValuesTest, CartesianIsTheFieldIn0p098MilliTeslaPerLsb) {
  ExpectValues(Rm3WhiskerValues({10, -20, 30}, Rm3Representation::kCartesian), 0.98, -1.96, 2.94);
}

TEST(Rm3WhiskerValuesTest, CartesianNegatesAllThreeComponentsWhenZIsNegative) {
  ExpectValues(Rm3WhiskerValues({10, -20, -30}, Rm3Representation::kCartesian), -0.98, 1.96, 2.94);
}

TEST(Rm3WhiskerArrayBuilderTest, ListsTheWhiskersByMultiplexerRowsAndSensorColumnsWithTheDriversOddRowOffset) {
  Readings readings{};
  for (int i = 0; i < kNumWhiskers; ++i) readings[i] = {0, 0, static_cast<int16_t>(100 + i)};
  const ros::WhiskerArray message = Rm3WhiskerArrayBuilder(Rm3Representation::kSpherical).Build({3, 50}, readings);
  EXPECT_EQ(message.header.stamp.sec, 3);
  EXPECT_EQ(message.header.stamp.nanosec, 50u);
  EXPECT_EQ(message.header.frame_id, "");
  EXPECT_EQ(message.num_mux, 8);
  EXPECT_EQ(message.num_sensors, 8);
  EXPECT_EQ(message.representation, "Spherical");
  ASSERT_EQ(message.whiskers.size(), size_t{kNumWhiskers});
  const ros::Whisker& w = message.whiskers[WhiskerIndex(5, 2)];
  EXPECT_EQ(w.pos.row_num, 5);
  EXPECT_EQ(w.pos.col_num, 2);
  EXPECT_EQ(w.pos.offset_y, -0.5f);
  EXPECT_FLOAT_EQ(w.z, static_cast<float>(0.098 * (100 + WhiskerIndex(5, 2))));
  EXPECT_EQ(message.whiskers[WhiskerIndex(4, 7)].pos.offset_y, 0.0f);
  EXPECT_FALSE(w.has_error);
}

TEST(Rm3WhiskerArrayBuilderTest, CartesianMessagesSayCartesian) {
  EXPECT_EQ(Rm3WhiskerArrayBuilder(Rm3Representation::kCartesian).Build({}, Readings{}).representation, "Cartesian");
}

TEST(Rm3WhiskerArrayBuilderTest, FlagsASensorAfterFiveAllZeroReadsUntilItReadsAnythingElse) {
  Readings readings{};
  for (auto& r : readings) r = {1, 2, 3};
  readings[9] = {0, 0, 0};
  Rm3WhiskerArrayBuilder builder(Rm3Representation::kCartesian);
  for (int cycle = 1; cycle <= 4; ++cycle) EXPECT_FALSE(builder.Build({}, readings).whiskers[9].has_error) << cycle;
  const ros::WhiskerArray fifth = builder.Build({}, readings);
  EXPECT_TRUE(fifth.whiskers[9].has_error);
  EXPECT_FALSE(fifth.whiskers[8].has_error);
  EXPECT_TRUE(builder.Build({}, readings).whiskers[9].has_error);
  readings[9] = {0, 0, 1};
  EXPECT_FALSE(builder.Build({}, readings).whiskers[9].has_error);
}

TEST(Rm3WhiskersRateTest, RatesWhoseFramesFallOnEvery50MsStepAreValid) {
  for (double rate_hz : {20.0, 40.0, 100.0, 200.0, 1000.0}) {
    EXPECT_TRUE(Rm3WhiskersRateIsValid(rate_hz, nullptr)) << rate_hz;
  }
}

TEST(Rm3WhiskersRateTest, OtherRatesAreRefusedWithTheRule) {
  for (const auto& [rate_hz, text] :
       {std::pair{10.0, "10"}, std::pair{50.0, "50"}, std::pair{25.0, "25"}, std::pair{0.0, "0"},
        std::pair{-20.0, "-20"}}) {
    std::string why;
    EXPECT_FALSE(Rm3WhiskersRateIsValid(rate_hz, &why));
    EXPECT_EQ(why, std::string("sensor_rate_hz must be a multiple of 20 Hz, so that frames fall on the RM3 driver's "
                               "50 ms /whiskers steps (e.g. 20, 100 or 200 Hz), got ") +
                       text);
  }
}

TEST(Rm3RepresentationTest, ParsesTheCommandLineNamesAndRefusesOthers) {
  EXPECT_EQ(ParseRm3Representation("spherical"), Rm3Representation::kSpherical);
  EXPECT_EQ(ParseRm3Representation("cartesian"), Rm3Representation::kCartesian);
  try {
    ParseRm3Representation("Spherical");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown RM3 whisker representation 'Spherical'; expected spherical or cartesian");
  }
}

}  // namespace
}  // namespace wb
