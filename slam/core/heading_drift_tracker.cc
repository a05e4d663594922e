#include "slam/core/heading_drift_tracker.h"

#include <algorithm>
#include <vector>

#include "common/option_rules.h"

namespace wb {

bool HeadingDriftTrackerOptions::IsValid(std::string* why) const {
  return RequirePositive(heading_drift_window_s, "heading_drift_window_s", why) &&
         RequirePart(fit, "heading_drift_", why);
}

namespace core {

// The samples run back over the live window's nodes, then the decided ones
// (a merged node at its host's pose and offset).
void HeadingDriftTracker::Update(const NodeGraph& g, int anchor) {
  if (!options_.heading_drift_estimation) return;
  const double end_s = static_cast<double>(g.nodes[static_cast<size_t>(anchor)].stamp_ns) * 1e-9;
  std::vector<internal::HeadingDriftSample> samples;
  double turned_rad = 0.0;  // odometry heading change from the anchor back to the node
  const auto add = [&](int64_t stamp_ns, double previous_yaw_rad, double world_yaw_rad, double odom_yaw_rad) {
    const double stamp_s = static_cast<double>(stamp_ns) * 1e-9;
    if (stamp_s < end_s - options_.heading_drift_window_s) return false;
    samples.push_back({stamp_s, turned_rad, NormalizeAngle(world_yaw_rad - odom_yaw_rad)});
    turned_rad -= previous_yaw_rad;  // nodes are a fraction of a turn apart: no wrap
    return true;
  };
  bool more = true;
  for (int n = anchor; more && n >= static_cast<int>(g.decided_live); --n) {
    const Node& node = g.nodes[static_cast<size_t>(n)];
    more = add(node.stamp_ns, node.T_previous_node.yaw_rad, g.graph.pose(n).yaw_rad, node.T_odom_node.yaw_rad);
  }
  for (auto d = decided_.rbegin(); more && d != decided_.rend(); ++d) {
    more = add(d->stamp_ns, d->previous_yaw_rad, g.DecidedPose(g.graph, d->host_id, d->T_host_node).yaw_rad,
               d->odom_yaw_rad);
  }
  std::reverse(samples.begin(), samples.end());
  for (size_t k = 1; k < samples.size(); ++k) {  // unwrap: neighbours differ by far less than pi
    samples[k].correction_rad =
        samples[k - 1].correction_rad + NormalizeAngle(samples[k].correction_rad - samples[k - 1].correction_rad);
  }
  drift_ = internal::FitHeadingDrift(samples, options_.fit);
}

void HeadingDriftTracker::AddDecided(const Node& node, const DecidedNode& decided) {
  decided_.push_back(
      {node.stamp_ns, node.T_previous_node.yaw_rad, node.T_odom_node.yaw_rad, decided.host_id, decided.T_host_node});
}

void HeadingDriftTracker::ForgetBefore(int64_t first_live_stamp_ns) {
  const int64_t keep_ns = first_live_stamp_ns - static_cast<int64_t>(options_.heading_drift_window_s * 1e9);
  while (!decided_.empty() && decided_.front().stamp_ns < keep_ns) decided_.pop_front();
}

double HeadingDriftTracker::YawAdjustRad(int64_t elapsed_ns, double turned_rad) const {
  if (!drift_.fitted) return 0.0;
  return drift_.rate_radps * static_cast<double>(elapsed_ns) * 1e-9 + drift_.per_turn * turned_rad;
}

}  // namespace core
}  // namespace wb
