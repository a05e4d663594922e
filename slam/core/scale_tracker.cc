#include "slam/core/scale_tracker.h"

#include <cmath>

#include "common/option_rules.h"

namespace wb {

bool ScaleTrackerOptions::IsValid(std::string* why) const {
  return RequireNotNegative(scale_refresh_change, "scale_refresh_change", why) &&
         RequirePart(estimator, "scale_", why);
}

namespace core {

void ScaleTracker::AddFrame(const Se2& step, const Se2& T_odom_robot, const std::vector<TipObservation>& contacts) {
  if (!options_.scale_estimation) return;
  touching_.clear();
  tip_forward_m_.clear();
  for (const TipObservation& tip : contacts) {
    touching_.push_back(tip.whisker);
    tip_forward_m_.push_back(tip.tip_robot_m.x());
  }
  estimator_.AddFrame(step.x_m, T_odom_robot.yaw_rad, touching_, tip_forward_m_);
}

bool ScaleTracker::Refresh() {
  const double scale = current();
  if (std::abs(scale - live_) < options_.scale_refresh_change) return false;
  live_ = scale;
  return true;
}

}  // namespace core
}  // namespace wb
