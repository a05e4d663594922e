#pragma once

// Stage 7 of "core", scale: the odometry's distance scale from the whiskers
// passing edges (internal/odometry_scale.h), which the live graph adopts when
// it moved enough, and the final graph at the end.

#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/estimator.h"
#include "slam/internal/odometry_scale.h"
#include "slam/internal/se2.h"

namespace wb {

struct ScaleTrackerOptions {
  bool scale_estimation = true;  // the screws slip 6-9 %, which no loop closure can see (docs/odometry.md)
  double scale_refresh_change = 0.002;  // re-solving the live graph costs: a few times per run
  internal::OdometryScaleOptions estimator;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(scale_estimation, "estimate the odometry distance scale from the whiskers"));
    v(WB_FIELD(scale_refresh_change, "change of the estimate the live graph adopts"));
    v.Nest("scale_", estimator);
  }
  bool IsValid(std::string* why) const;
};

namespace core {

class ScaleTracker {
 public:
  explicit ScaleTracker(const ScaleTrackerOptions& options) : options_(options), estimator_(options.estimator) {}

  // One frame: its odometry motion since the previous frame, its odometry pose and its contacts.
  void AddFrame(const Se2& step, const Se2& T_odom_robot, const std::vector<TipObservation>& contacts);
  // True per odometry distance as estimated now (1 with the estimation off).
  double current() const { return options_.scale_estimation ? estimator_.scale() : 1.0; }
  // The scale in the live graph's odometry edges.
  double live() const { return live_; }
  // Adopts the current estimate as the live one if it moved by
  // scale_refresh_change; returns whether it did (the live graph must follow).
  bool Refresh();

 private:
  ScaleTrackerOptions options_;
  internal::OdometryScaleEstimator estimator_;
  double live_ = 1.0;
  std::vector<int> touching_;  // AddFrame's buffers
  std::vector<double> tip_forward_m_;
};

}  // namespace core
}  // namespace wb
