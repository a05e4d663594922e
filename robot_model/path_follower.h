#pragma once

// Drives the robot along a Track: feed-forward twist of the reference plus
// proportional feedback on the pose error, in the robot frame (the RM3 is
// omnidirectional, so x, y and yaw are corrected independently). It watches the
// ground truth, like a tele-operator standing beside the field: the track is
// what the robot really drives, and odometry drifts away from it.

#include <string>

#include "robot_model/kinematics.h"
#include "robot_model/tracks.h"

namespace wb {

struct FollowerOptions {
  double position_gain_per_s = 1.5;
  double yaw_gain_per_s = 2.0;
  double max_speed_mps = 0.35;     // the screws' useful range at 30 deg helix (about 75 RPM)
  double max_yaw_rate_radps = 0.8;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

double WrapAngle(double angle_rad);

// The command towards `reference` from `actual`. Throws std::invalid_argument
// for invalid options.
Twist2 FollowTrack(const TrackSample& reference, const Pose2& actual, const FollowerOptions& options);

}  // namespace wb
