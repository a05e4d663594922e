#include "slam/core/loop_verifier.h"

#include <cmath>
#include <vector>

#include "common/option_rules.h"

namespace wb {

bool VerificationOptions::IsValid(std::string* why) const {
  return RequirePositive(icp_coarse_correspondence_m, "icp_coarse_correspondence_m", why) &&
         Require(icp_fine_correspondence_m > 0.0 && icp_fine_correspondence_m <= icp_coarse_correspondence_m,
                 "icp_fine_correspondence_m must be positive and at most icp_coarse_correspondence_m (" +
                     NumberText(icp_coarse_correspondence_m) + "), got " +
                     NumberText(icp_fine_correspondence_m),
                 why) &&
         RequireAtLeast(icp_max_iterations, 1, "icp_max_iterations", why) &&
         RequirePositive(inlier_distance_m, "inlier_distance_m", why) &&
         RequireFraction(min_inlier_ratio, "min_inlier_ratio", why) &&
         RequirePositive(max_inlier_rmse_m, "max_inlier_rmse_m", why) &&
         RequirePositive(max_correction_m, "max_correction_m", why) &&
         RequirePositive(max_correction_rad, "max_correction_rad", why) &&
         RequireAtLeast(ambiguity_restarts, 0, "ambiguity_restarts", why) &&
         RequireNotNegative(ambiguity_tolerance_m, "ambiguity_tolerance_m", why) &&
         RequireNotNegative(ambiguity_tolerance_rad, "ambiguity_tolerance_rad", why) &&
         RequireFraction(ambiguity_inlier_fraction, "ambiguity_inlier_fraction", why);
}

namespace core {

namespace {

// Coarse, halfway, fine.
internal::Icp2dOptions IcpOptions(const VerificationOptions& o) {
  internal::Icp2dOptions icp;
  icp.max_correspondence_m = {o.icp_coarse_correspondence_m,
                              0.5 * (o.icp_coarse_correspondence_m + o.icp_fine_correspondence_m),
                              o.icp_fine_correspondence_m};
  icp.max_iterations = o.icp_max_iterations;
  icp.inlier_distance_m = o.inlier_distance_m;
  return icp;
}

}  // namespace

LoopVerifier::LoopVerifier(const VerificationOptions& options) : options_(options), icp_(IcpOptions(options)) {}

std::optional<Se2> LoopVerifier::Verify(const internal::Cloud& target_m, const internal::Cloud& scan_m,
                                        const Se2& guess) const {
  internal::ScanMatcher2d matcher(target_m);
  const internal::Icp2dResult fit = matcher.Align(scan_m, guess, icp_);
  if (!GoodFit(fit) || !Plausible(guess, fit.T_target_source) || Ambiguous(matcher, scan_m, guess, fit)) {
    return std::nullopt;
  }
  return fit.T_target_source;
}

bool LoopVerifier::GoodFit(const internal::Icp2dResult& r) const {
  return r.converged && r.inlier_ratio >= options_.min_inlier_ratio && r.inlier_rmse_m <= options_.max_inlier_rmse_m;
}

bool LoopVerifier::Plausible(const Se2& guess, const Se2& fit) const {
  const Se2 correction = guess.inverse() * fit;
  return correction.translation().norm() <= options_.max_correction_m &&
         std::abs(correction.yaw_rad) <= options_.max_correction_rad;
}

// Within the plausible correction region around the guess there must be
// one good fit: ICP restarted on two rings around the guess and turned
// either way by max_correction_rad must not end in another fit about as
// good. A repeated pattern (boxes of one size along a track), a direction
// without structure (a scan along a wall) or a scan too small to fix its
// heading fails this.
bool LoopVerifier::Ambiguous(internal::ScanMatcher2d& matcher, const internal::Cloud& scan, const Se2& guess,
                             const internal::Icp2dResult& best) const {
  if (options_.ambiguity_restarts <= 0) return false;
  std::vector<Se2> starts = {guess * Se2{0.0, 0.0, options_.max_correction_rad},
                             guess * Se2{0.0, 0.0, -options_.max_correction_rad}};
  for (const double radius_m : {0.5 * options_.max_correction_m, options_.max_correction_m}) {
    for (int k = 0; k < options_.ambiguity_restarts; ++k) {
      const double angle_rad = 2.0 * M_PI * k / options_.ambiguity_restarts;
      starts.push_back(guess * Se2{radius_m * std::cos(angle_rad), radius_m * std::sin(angle_rad), 0.0});
    }
  }
  for (const Se2& start : starts) {
    const internal::Icp2dResult rival = matcher.Align(scan, start, icp_);
    if (!rival.converged || rival.inlier_ratio < options_.ambiguity_inlier_fraction * best.inlier_ratio ||
        rival.inlier_rmse_m > options_.max_inlier_rmse_m || !Plausible(guess, rival.T_target_source)) {
      continue;
    }
    const Se2 difference = best.T_target_source.inverse() * rival.T_target_source;
    if (difference.translation().norm() > options_.ambiguity_tolerance_m ||
        std::abs(difference.yaw_rad) > options_.ambiguity_tolerance_rad) {
      return true;
    }
  }
  return false;
}

}  // namespace core
}  // namespace wb
