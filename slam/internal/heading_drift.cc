#include "slam/internal/heading_drift.h"

#include <Eigen/Dense>

namespace wb {
namespace internal {

HeadingDrift FitHeadingDrift(const std::vector<HeadingDriftSample>& samples, const HeadingDriftOptions& options) {
  HeadingDrift drift;
  if (samples.size() < 3 || samples.back().stamp_s - samples.front().stamp_s < options.min_span_s) return drift;
  const HeadingDriftSample& last = samples.back();
  // Unknowns (offset, rate, per_turn); normal equations of the whitened rows.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  const double w = 1.0 / (options.sample_sigma_rad * options.sample_sigma_rad);
  for (const HeadingDriftSample& s : samples) {
    const Eigen::Vector3d row(1.0, s.stamp_s - last.stamp_s, s.turned_rad - last.turned_rad);
    normal += w * row * row.transpose();
    rhs += w * row * s.correction_rad;
  }
  normal(1, 1) += 1.0 / (options.rate_prior_sigma_radps * options.rate_prior_sigma_radps);
  normal(2, 2) += 1.0 / (options.scale_prior_sigma * options.scale_prior_sigma);
  const Eigen::Vector3d x = normal.ldlt().solve(rhs);
  drift.rate_radps = x(1);
  drift.per_turn = x(2);
  drift.fitted = true;
  return drift;
}

}  // namespace internal
}  // namespace wb
