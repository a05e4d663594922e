#pragma once

// Self-calibration of the odometry's distance scale from the whiskers alone.
// The eight whiskers of one array sit one behind the other at known places on
// the robot; when the robot drives straight over an edge (a box's front or
// back, a wall's end), each of them starts (or stops) touching it when the
// robot has moved by the difference of their tips' forward coordinates. The
// odometry's distance between those events, regressed on the tips' forward
// coordinates, gives true distance per odometry distance: the screws slip
// about 6-9 % (docs/odometry.md), which no loop closure can see, since a
// uniformly scaled loop still closes.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/fields.h"

namespace wb {
namespace internal {

struct OdometryScaleOptions {
  // Edges measured before the estimate is used: a sparse configuration's few
  // edges scatter more than they correct (slam/README.md, odometry scale).
  int min_groups = 10;
  int group_min_whiskers = 4;     // whiskers (of an array's eight) whose events make one edge's fit
  double group_max_rms_m = 0.01;  // fit residual: one straight edge
  int min_free_frames = 10;       // a whisker free this long before an onset (2 cm at 0.2 m/s): no chatter

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(min_groups, "edges measured before the estimate is used"));
    v(WB_FIELD(group_min_whiskers, "fewest whiskers an edge is measured by"));
    v(WB_FIELD(group_max_rms_m, "largest RMS residual of an edge's fit"));
    v(WB_FIELD(min_free_frames, "frames a whisker is free (or touching) before its onset (or release) counts"));
  }
  bool IsValid(std::string* why) const;
};

class OdometryScaleEstimator {
 public:
  // Throws std::invalid_argument for options that are not valid.
  explicit OdometryScaleEstimator(const OdometryScaleOptions& options);

  // One frame: the robot's forward odometry displacement since the previous
  // frame [m], the odometry heading [rad], and per whisker index whether it
  // touches and its tip's forward coordinate in the robot frame [m].
  void AddFrame(double forward_step_m, double yaw_rad, const std::vector<int>& touching_whiskers,
                const std::vector<double>& tip_forward_m);

  // True distance per odometry distance: the weighted median of the edges'
  // estimates, 1 until min_groups edges have been measured.
  double scale() const { return scale_; }
  int groups() const { return static_cast<int>(estimates_.size()); }

 private:
  struct Event {
    int whisker = 0;
    double tip_forward_m = 0.0;
    double s_m = 0.0;
  };
  struct Group {
    std::vector<Event> events;
    double first_s_m = 0.0;
    double yaw_rad = 0.0;
  };
  struct WhiskerState {
    bool touching = false;
    int frames_in_state = 0;
    double last_tip_forward_m = 0.0;
  };

  void AddEvent(int group_key, const Event& event, double yaw_rad);
  void Evaluate(const Group& group);

  OdometryScaleOptions options_;
  double s_m_ = 0.0;  // summed forward odometry displacement
  std::vector<WhiskerState> whiskers_;
  std::vector<Group> open_groups_;  // per (array, onset or release): 2 * whisker / 8 + release
  std::vector<std::pair<double, double>> estimates_;  // (scale, weight)
  double scale_ = 1.0;
};

}  // namespace internal
}  // namespace wb
