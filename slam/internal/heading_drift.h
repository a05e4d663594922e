#pragma once

// The gyro's heading drift, measured by the loop closures. The odometry
// heading errs by the gyro's scale error times the angle turned and by the
// integral of its bias, which walks (robot_model/odometry.h: 1.5 %,
// 3.88e-5 rad/s^2/sqrt(Hz)). Where loop closures hold the pose graph to the
// map, the graph's heading minus the odometry's is that error, and its recent
// course gives the drift to expect next: a heading rate (the bias now) and a
// heading per radian turned (the scale error). Applied to the odometry of a
// stretch with nothing to touch, it keeps the heading the graph carries round
// a bare circle from going off by the 10 deg that put the old passes beyond
// the loop search (docs/performance.md, the 1 km random track).

#include <vector>

namespace wb {
namespace internal {

struct HeadingDriftOptions {
  // Priors of the MAP fit, so that a window with little turning leaves the
  // scale near zero rather than trading it against the rate.
  double rate_prior_sigma_radps = 3e-3;  // the bias walk's 1 sigma after an hour and a half
  double scale_prior_sigma = 0.015;      // the gyro scale error (odometry.h)
  double sample_sigma_rad = 0.01;        // heading of a loop-closed node (CoreOptions::loop_sigma_rad)
  double min_span_s = 60.0;              // of samples before the fit is used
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
// squares with the priors above; samples in time order.
HeadingDrift FitHeadingDrift(const std::vector<HeadingDriftSample>& samples, const HeadingDriftOptions& options);

}  // namespace internal
}  // namespace wb
