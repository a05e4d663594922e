#include "robot_model/tracks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

TEST(Tracks, EveryTrackEndsWhereItStarted) {
  for (const std::string& name : TrackNames()) {
    TrackOptions options;
    options.name = name;
    options.seed = 5;
    const Track track = MakeTrack(options);
    const TrackSample end = track.At(track.duration_s());
    EXPECT_NEAR(end.pose.x_m, track.start().x_m, 1e-9) << name;
    EXPECT_NEAR(end.pose.y_m, track.start().y_m, 1e-9) << name;
    EXPECT_NEAR(std::remainder(end.pose.yaw_rad - track.start().yaw_rad, 2 * M_PI), 0.0, 1e-9) << name;
    EXPECT_EQ(track.loop_start_s().size(), 3u) << name;
  }
}

TEST(Tracks, LoopLengthsMatchTheDocumentedGeometry) {
  const double arcs = 4 * M_PI / 2;  // four quarter circles of radius 1 m
  TrackOptions options;
  options.loops = 1;
  options.name = "circle";
  EXPECT_NEAR(MakeTrack(options).length_m(), 12.0 + arcs, 1e-9);
  options.name = "eight";
  EXPECT_NEAR(MakeTrack(options).length_m(), 12.0 + arcs + 2 * M_PI, 1e-9);
  options.name = "u_shape";
  EXPECT_NEAR(MakeTrack(options).length_m(), 2 * (10.5 + M_PI), 1e-9);
  options.name = "line";
  EXPECT_NEAR(MakeTrack(options).length_m(), 14.0, 1e-9);
}

TEST(Tracks, CircleTurnsRightFourTimesPerLoop) {
  TrackOptions options;
  options.name = "circle";
  options.loops = 1;
  const Track track = MakeTrack(options);
  EXPECT_NEAR(track.At(track.duration_s()).pose.yaw_rad, -2 * M_PI, 1e-9);
}

TEST(Tracks, SpinTurnsTwiceOnTheSpot) {
  TrackOptions options;
  options.name = "spin";
  options.loops = 1;
  const Track track = MakeTrack(options);
  const TrackSample end = track.At(track.duration_s());
  EXPECT_NEAR(end.pose.yaw_rad, 4 * M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(track.length_m(), 0.0);
  for (double t = 0; t < track.duration_s(); t += 1.0) EXPECT_EQ(track.At(t).pose.x_m, 0.0);
}

TEST(Tracks, RandomTrackDependsOnTheSeedOnly) {
  TrackOptions options;
  options.name = "random";
  options.loops = 6;
  options.seed = 11;
  const Track a = MakeTrack(options), b = MakeTrack(options);
  EXPECT_EQ(a.duration_s(), b.duration_s());
  EXPECT_EQ(a.At(100).pose.x_m, b.At(100).pose.x_m);
  bool differs = false;
  for (uint64_t seed = 12; seed < 20 && !differs; ++seed) {
    options.seed = seed;
    const Track c = MakeTrack(options);
    differs = c.duration_s() != a.duration_s() || c.At(100).pose.x_m != a.At(100).pose.x_m;
  }
  EXPECT_TRUE(differs);
}

TEST(Tracks, ReferenceSpeedNeverExceedsTheCruiseSpeed) {
  TrackOptions options;
  options.name = "line";
  const Track track = MakeTrack(options);
  for (double t = 0; t < track.duration_s(); t += 0.05) {
    EXPECT_LE(std::abs(track.At(t).vx_mps), options.speed_mps + 1e-12);
  }
}

TEST(Tracks, UnknownNameOrTooFewLoopsIsRejectedWithTheReason) {
  TrackOptions options;
  options.name = "zigzag";
  try {
    MakeTrack(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown track 'zigzag'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("circle"), std::string::npos);
  }
  options.name = "circle";
  options.loops = 0;
  EXPECT_THROW(MakeTrack(options), std::invalid_argument);
}

}  // namespace
}  // namespace wb
