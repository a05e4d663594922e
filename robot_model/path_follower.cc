#include "robot_model/path_follower.h"

#include <algorithm>
#include <cmath>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {

bool FollowerOptions::IsValid(std::string* why) const {
  return RequireNotNegative(position_gain_per_s, "position_gain_per_s", why) &&
         RequireNotNegative(yaw_gain_per_s, "yaw_gain_per_s", why) &&
         RequirePositive(max_speed_mps, "max_speed_mps", why) &&
         RequirePositive(max_yaw_rate_radps, "max_yaw_rate_radps", why);
}

double WrapAngle(double angle_rad) { return std::remainder(angle_rad, 2.0 * M_PI); }

Twist2 FollowTrack(const TrackSample& reference, const Pose2& actual, const FollowerOptions& options) {
  ThrowUnlessValid(__func__, options);
  const double c = std::cos(actual.yaw_rad), s = std::sin(actual.yaw_rad);
  const double ex_world = reference.pose.x_m - actual.x_m;
  const double ey_world = reference.pose.y_m - actual.y_m;
  const double e_yaw = WrapAngle(reference.pose.yaw_rad - actual.yaw_rad);
  // Feed-forward is given in the reference's robot frame: turn it by the yaw error.
  const double cf = std::cos(e_yaw), sf = std::sin(e_yaw);
  Twist2 cmd;
  cmd.vx_mps = cf * reference.vx_mps - sf * reference.vy_mps + options.position_gain_per_s * (c * ex_world + s * ey_world);
  cmd.vy_mps = sf * reference.vx_mps + cf * reference.vy_mps + options.position_gain_per_s * (-s * ex_world + c * ey_world);
  cmd.wz_radps = reference.wz_radps + options.yaw_gain_per_s * e_yaw;
  const double speed = std::hypot(cmd.vx_mps, cmd.vy_mps);
  if (speed > options.max_speed_mps) {
    cmd.vx_mps *= options.max_speed_mps / speed;
    cmd.vy_mps *= options.max_speed_mps / speed;
  }
  cmd.wz_radps = std::clamp(cmd.wz_radps, -options.max_yaw_rate_radps, options.max_yaw_rate_radps);
  return cmd;
}

}  // namespace wb
