// The arena layout and the tracks are designed together (docs/tracks.md):
// boxes pass under the body between the screws, walls stay clear of the
// chassis. These tests drive the reference poses past every obstacle, on the
// track and as realistic driving strays from it at worst.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "physics/arena.h"
#include "robot_model/driving_error.h"
#include "simulator/calibration_places.h"
#include "simulator/rm3_robot.h"
#include "robot_model/tracks.h"

namespace wb {
namespace {

struct Rect {
  double cx, cy, yaw, half_x, half_y;
};

// Separating-axis test for two oriented rectangles in the plane.
bool Overlap(const Rect& a, const Rect& b) {
  const Rect* rects[2] = {&a, &b};
  for (const Rect* r : rects) {
    for (int axis = 0; axis < 2; ++axis) {
      const double ax = axis == 0 ? std::cos(r->yaw) : -std::sin(r->yaw);
      const double ay = axis == 0 ? std::sin(r->yaw) : std::cos(r->yaw);
      auto radius = [&](const Rect& q) {
        return q.half_x * std::abs(std::cos(q.yaw) * ax + std::sin(q.yaw) * ay) +
               q.half_y * std::abs(-std::sin(q.yaw) * ax + std::cos(q.yaw) * ay);
      };
      const double distance = std::abs((b.cx - a.cx) * ax + (b.cy - a.cy) * ay);
      if (distance > radius(a) + radius(b)) return false;
    }
  }
  return true;
}

Rect ObstacleRect(const Obstacle& o) {
  const Eigen::Vector3d size = ObstacleSize(o.kind);
  return {o.x_m, o.y_m, o.yaw_rad, size.x() / 2, size.y() / 2};
}

Rect AtPose(const Pose2& pose, double x_robot, double y_robot, double half_x, double half_y) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return {pose.x_m + c * x_robot - s * y_robot, pose.y_m + s * x_robot + c * y_robot, pose.yaw_rad, half_x, half_y};
}

// Distance from a point to an oriented rectangle (0 inside).
double Distance(const Pose2& point, const Rect& r) {
  const double dx = point.x_m - r.cx, dy = point.y_m - r.cy;
  const double u = std::cos(r.yaw) * dx + std::sin(r.yaw) * dy;
  const double v = -std::sin(r.yaw) * dx + std::cos(r.yaw) * dy;
  return std::hypot(std::max(0.0, std::abs(u) - r.half_x), std::max(0.0, std::abs(v) - r.half_y));
}

std::vector<TrackOptions> AllTracks() {
  std::vector<TrackOptions> tracks;
  for (const std::string& name : TrackNames()) {
    for (uint64_t seed : {1, 2, 3}) {
      TrackOptions options;
      options.name = name;
      options.loops = 1;
      options.seed = seed;
      if (name == "random") options.loops = 6;
      tracks.push_back(options);
      if (name != "random") break;
    }
  }
  return tracks;
}

// Asserts that along `track` in `layout`, shifted to its left by
// `lateral_offset_m` and turned by `heading_error_rad`, no screw runs into a box
// or brick and no wall or block touches the chassis.
void ExpectClearOfObstacles(const Track& track, const std::string& label,
                            const ArenaLayout& layout = ThesisArenaLayout(), double lateral_offset_m = 0.0,
                            double heading_error_rad = 0.0) {
  const Rm3Options robot;
  for (double t = 0; t <= track.duration_s(); t += 0.05) {
    const Pose2 on_track = track.At(t).pose;
    const Pose2 pose = {on_track.x_m - std::sin(on_track.yaw_rad) * lateral_offset_m,
                        on_track.y_m + std::cos(on_track.yaw_rad) * lateral_offset_m,
                        on_track.yaw_rad + heading_error_rad};
    const Rect chassis = AtPose(pose, 0, 0, robot.chassis_size_m.x() / 2, robot.chassis_size_m.y() / 2);
    for (const Obstacle& o : layout.obstacles) {
      const Rect obstacle = ObstacleRect(o);
      if (StandsBesideTheTrack(o.kind)) {
        ASSERT_FALSE(Overlap(chassis, obstacle)) << label << " at t = " << t << " s hits " << ObstacleName(o.kind)
                                                 << " at (" << o.x_m << ", " << o.y_m << ")";
        continue;
      }
      for (int i = 0; i < kNumScrews; ++i) {
        const Rect screw = AtPose(pose, kScrewSideX[i] * robot.screw_x_m, kScrewSideY[i] * robot.screw_y_m,
                                  robot.screw_length_m / 2, robot.kinematics.radius_m);
        ASSERT_FALSE(Overlap(screw, obstacle)) << label << " at t = " << t << " s: screw " << kScrewNames[i]
                                               << " runs into " << ObstacleName(o.kind) << " at (" << o.x_m << ", "
                                               << o.y_m << ")";
      }
    }
  }
}

TEST(ArenaClearance, NoScrewEverRunsIntoABoxAndNoWallTouchesTheChassis) {
  for (const TrackOptions& options : AllTracks()) {
    ExpectClearOfObstacles(MakeTrack(options), options.name + " (seed " + std::to_string(options.seed) + ")");
  }
}

// Realistic driving (robot_model/driving_error.h) at its worst: the offset and
// the heading error at their bounds, to either side, all along every track, in both arenas.
TEST(ArenaClearance, TheWorstDrivingErrorStillKeepsTheScrewsOffEveryBoxAndTheChassisOffEveryWall) {
  const DrivingErrorOptions driving;
  const double heading_rad = driving.max_heading_error_deg * M_PI / 180.0;
  for (const ArenaLayout& layout : {ThesisArenaLayout(), LabArenaLayout()}) {
    for (const TrackOptions& options : AllTracks()) {
      const Track track = MakeTrack(options);
      for (double lateral_offset_m : {-driving.max_lateral_offset_m, driving.max_lateral_offset_m}) {
        for (double heading_error_rad : {-heading_rad, heading_rad}) {
          ExpectClearOfObstacles(track,
                                 layout.name + ", " + options.name + " driven " + std::to_string(lateral_offset_m) +
                                     " m, " + std::to_string(heading_error_rad) + " rad off",
                                 layout, lateral_offset_m, heading_error_rad);
        }
      }
    }
  }
}

TEST(LabArenaClearance, NoScrewEverRunsIntoABrickAndNoWallOrBlockTouchesTheChassis) {
  for (const TrackOptions& options : AllTracks()) {
    ExpectClearOfObstacles(MakeTrack(options), "lab, " + options.name + " (seed " + std::to_string(options.seed) + ")",
                           LabArenaLayout());
  }
}

TEST(ArenaClearance, CalibrationSpinsClearEveryObstacleAndOnlyBrickPlacesHaveABoxWithinReach) {
  const ArenaLayout layout = ThesisArenaLayout();
  const Rm3Options robot;
  for (const CalibrationPlace& place : CalibrationPlaces()) {
    const Track track = MakeTrack(CalibrationSpinOptions(place, 1).track);
    ExpectClearOfObstacles(track, "spin at " + place.name);
    std::set<size_t> under_whiskers;
    double nearest_wall_m = 1e9;
    for (double t = 0; t <= track.duration_s(); t += 0.05) {
      const Rect bottom_field = AtPose(track.At(t).pose, 0, 0, 0.3, 0.2);
      for (size_t k = 0; k < layout.obstacles.size(); ++k) {
        if (Overlap(bottom_field, ObstacleRect(layout.obstacles[k]))) under_whiskers.insert(k);
      }
    }
    for (const Obstacle& o : layout.obstacles) {
      if (StandsBesideTheTrack(o.kind)) nearest_wall_m = std::min(nearest_wall_m, Distance(place.pose, ObstacleRect(o)));
    }
    const bool bricks = place.kind == "bricks" || place.kind == "spoiled";
    EXPECT_EQ(under_whiskers.size(), bricks ? 1u : 0u) << place.name;
    // Side whisker tips reach 0.59 m from the centre, the chassis corners 0.62 m,
    // which ExpectClearOfObstacles keeps off every wall: no place has a wall in reach.
    if (place.kind == "wall") {
      EXPECT_LT(nearest_wall_m, 0.8) << place.name;
    }
    EXPECT_EQ(place.moving_obstacles.empty(), place.kind != "spoiled") << place.name;
  }
}

// The obstacles of `layout` that `track` passes: a box or brick under the body
// between the screws, a wall or block within the side whiskers' reach (0.525 m
// from the centre line).
std::set<size_t> PassedObstacles(const Track& track, const ArenaLayout& layout) {
  const Rm3Options robot;
  std::set<size_t> passed;
  for (double t = 0; t <= track.duration_s(); t += 0.05) {
    const Pose2 pose = track.At(t).pose;
    const Rect reach = AtPose(pose, 0, 0, robot.chassis_size_m.x() / 2, 0.53);
    const Rect body = AtPose(pose, 0, 0, robot.chassis_size_m.x() / 2, 0.2);
    for (size_t k = 0; k < layout.obstacles.size(); ++k) {
      const Obstacle& o = layout.obstacles[k];
      if (Overlap(StandsBesideTheTrack(o.kind) ? reach : body, ObstacleRect(o))) passed.insert(k);
    }
  }
  return passed;
}

// Asserts that some track of AllTracks passes every obstacle of `layout`.
void ExpectEveryObstaclePassed(const ArenaLayout& layout) {
  std::set<size_t> passed;
  for (const TrackOptions& options : AllTracks()) {
    const std::set<size_t> by_track = PassedObstacles(MakeTrack(options), layout);
    passed.insert(by_track.begin(), by_track.end());
  }
  for (size_t k = 0; k < layout.obstacles.size(); ++k) {
    EXPECT_TRUE(passed.count(k)) << ObstacleName(layout.obstacles[k].kind) << " at (" << layout.obstacles[k].x_m
                                 << ", " << layout.obstacles[k].y_m << ") of the " << layout.name
                                 << " arena is never reached by any whisker";
  }
}

TEST(ArenaClearance, EveryBoxPassesUnderTheBodyOnSomeTrackAndEveryWallBesideIt) {
  ExpectEveryObstaclePassed(ThesisArenaLayout());
}

TEST(LabArenaClearance, EveryBrickPassesUnderTheBodyOnSomeTrackAndEveryWallAndBlockBesideIt) {
  ExpectEveryObstaclePassed(LabArenaLayout());
}

TEST(LabArenaClearance, EachThesisTrackPassesOverABrickAndBesideAWallOrBlock) {
  const ArenaLayout layout = LabArenaLayout();
  for (const std::string name : {"line", "circle", "u_shape", "eight"}) {
    TrackOptions options;
    options.name = name;
    options.loops = 1;
    int bricks = 0, beside = 0;
    for (size_t k : PassedObstacles(MakeTrack(options), layout)) {
      ++(StandsBesideTheTrack(layout.obstacles[k].kind) ? beside : bricks);
    }
    EXPECT_GE(bricks, 1) << name;
    EXPECT_GE(beside, 1) << name;
  }
}

}  // namespace
}  // namespace wb
