#include "slam/internal/heading_drift.h"

#include <Eigen/Dense>
#include <stdexcept>

#include "common/option_rules.h"

namespace wb {
namespace internal {

namespace {

// Priors of the MAP fit, so that a window with little turning leaves the
// scale near zero rather than trading it against the rate.
constexpr double kRatePriorSigma_radps = 3e-3;  // the bias walk's 1 sigma after an hour and a half
constexpr double kScalePriorSigma = 0.015;      // the gyro scale error (odometry.h)
constexpr double kSampleSigma_rad = 0.01;       // heading of a loop-closed node (PoseGraphOptions::loop_sigma_rad)

}  // namespace

bool HeadingDriftOptions::IsValid(std::string* why) const {
  return RequireNotNegative(min_span_s, "min_span_s", why);
}

HeadingDrift FitHeadingDrift(const std::vector<HeadingDriftSample>& samples, const HeadingDriftOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("heading drift fit: " + why);
  HeadingDrift drift;
  if (samples.size() < 3 || samples.back().stamp_s - samples.front().stamp_s < options.min_span_s) return drift;
  const HeadingDriftSample& last = samples.back();
  // Unknowns (offset, rate, per_turn); normal equations of the whitened rows.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  const double w = 1.0 / (kSampleSigma_rad * kSampleSigma_rad);
  for (const HeadingDriftSample& s : samples) {
    const Eigen::Vector3d row(1.0, s.stamp_s - last.stamp_s, s.turned_rad - last.turned_rad);
    normal += w * row * row.transpose();
    rhs += w * row * s.correction_rad;
  }
  normal(1, 1) += 1.0 / (kRatePriorSigma_radps * kRatePriorSigma_radps);
  normal(2, 2) += 1.0 / (kScalePriorSigma * kScalePriorSigma);
  const Eigen::Vector3d x = normal.ldlt().solve(rhs);
  drift.rate_radps = x(1);
  drift.per_turn = x(2);
  drift.fitted = true;
  return drift;
}

}  // namespace internal
}  // namespace wb
