#pragma once

// The gyro's heading drift, measured by the loop closures. The odometry
// heading errs by the gyro's scale error times the angle turned and by the
// integral of its bias, which walks (robot_model/odometry.h: 1.5 %,
// 3.88e-5 rad/s^2/sqrt(Hz)). Where loop closures hold the pose graph to the
// map, the graph's heading minus the odometry's is that error, and its recent
// course gives the drift to expect next: a heading rate (the bias now) and a
// heading per radian turned (the scale error). Applied to the odometry of a
// stretch with nothing to touch, it keeps the old passes within the loop
// search after a bare circle (docs/performance.md, the 1 km random track).

#include <string>
#include <vector>

#include "common/fields.h"

namespace wb {
namespace internal {

struct HeadingDriftOptions {
  double min_span_s = 60.0;  // of samples before the fit is used

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(min_span_s, "time the samples must span before the fit is used"));
  }
  bool IsValid(std::string* why) const;
};

struct HeadingDriftSample {
  double stamp_s = 0.0;
  double turned_rad = 0.0;      // signed odometry heading change from any fixed node, unwrapped
  double correction_rad = 0.0;  // graph heading - odometry heading, unwrapped along the samples
};

struct HeadingDrift {
  double rate_radps = 0.0;  // heading to add per second of odometry
  double per_turn = 0.0;    // heading to add per radian the odometry turned
  bool fitted = false;      // false: too few samples, both zero
};

// correction = a + rate (t - t_last) + per_turn (turned - turned_last), least
// squares with priors on rate and per_turn; samples in time order. Throws
// std::invalid_argument for options that are not valid.
HeadingDrift FitHeadingDrift(const std::vector<HeadingDriftSample>& samples, const HeadingDriftOptions& options);

}  // namespace internal
}  // namespace wb
