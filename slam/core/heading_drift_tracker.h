#pragma once

// Stage 7 of "core", heading: the gyro's heading drift (rate and per radian
// turned) measured by the loop closures over the recent window
// (internal/heading_drift.h) and applied to the odometry of new nodes.

#include <cstdint>
#include <deque>
#include <string>

#include "common/fields.h"
#include "slam/core/node_graph.h"
#include "slam/internal/heading_drift.h"

namespace wb {

struct HeadingDriftTrackerOptions {
  bool heading_drift_estimation = true;  // without it a bare circle late in a long run loses the map (slam/README.md)
  // Recent enough for the walking bias: it moves by 6.7e-4 rad/s (1 sigma) in 300 s.
  double heading_drift_window_s = 300.0;
  internal::HeadingDriftOptions fit;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(heading_drift_estimation, "fit the gyro's heading drift and apply it to new odometry edges"));
    v(WB_FIELD(heading_drift_window_s, "run time before a loop closure whose nodes the fit takes"));
    v.Nest("heading_drift_", fit);
  }
  bool IsValid(std::string* why) const;
};

namespace core {

// What the heading-drift fit needs of a decided node (within heading_drift_window_s).
struct DecidedHeading {
  int64_t stamp_ns = 0;
  double previous_yaw_rad = 0.0;  // odometry turn from the node before
  double odom_yaw_rad = 0.0;
  int64_t host_id = 0;
  Se2 T_host_node;
};

class HeadingDriftTracker {
 public:
  explicit HeadingDriftTracker(const HeadingDriftTrackerOptions& options) : options_(options) {}

  // Refits the drift on the nodes up to 'anchor' (which just closed a loop)
  // within the window: the graph's heading there is held by the loop closures.
  void Update(const NodeGraph& g, int anchor);
  // A node that left the live window, and the first stamp of the live window
  // (older decided nodes are no longer sampled).
  void AddDecided(const Node& node, const DecidedNode& decided);
  void ForgetBefore(int64_t first_live_stamp_ns);
  // The heading drift expected over an odometry motion of elapsed_ns that turned turned_rad.
  double YawAdjustRad(int64_t elapsed_ns, double turned_rad) const;

 private:
  HeadingDriftTrackerOptions options_;
  internal::HeadingDrift drift_;
  std::deque<DecidedHeading> decided_;  // the decided nodes within the window
};

}  // namespace core
}  // namespace wb
