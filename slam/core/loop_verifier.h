#pragma once

// Stage 4 of "core": registration and verification of a loop candidate. The
// scan is registered onto the target by ICP in SE(2) (internal/registration.h)
// from the odometry's guess, and the fit becomes a loop edge only if it is
// good, a plausible correction of the guess and unique: ICP restarted around
// the guess must not end in another fit about as good (repeated patterns,
// scans along a wall). The place test (place_gate.h) comes before it.

#include <optional>
#include <string>

#include "common/fields.h"
#include "slam/internal/registration.h"
#include "slam/internal/se2.h"

namespace wb {

struct VerificationOptions {
  double icp_coarse_correspondence_m = 0.4;  // pulls in up to about the search radius
  double icp_fine_correspondence_m = 0.06;
  int icp_max_iterations = 30;               // per pass (coarse, 0.15 m, fine)
  double inlier_distance_m = 0.02;           // tips are within 1-12 mm of the truth (docs/replay.md)
  // Same-direction passes fit with 0.9-1.0 of the tips within 2 cm; a pass in
  // the other direction (masts trail the other way) or a wrong place fits
  // worse (slam/README.md, verification).
  double min_inlier_ratio = 0.85;
  double max_inlier_rmse_m = 0.01;
  double max_correction_m = 0.6;     // largest plausible drift correction between passes
  // Heading drift between passes: the gyro's scale error alone (odom_sigma_yaw_per_rad, 1.5 %) is
  // 0.094 rad (1 sigma) over one loop's 2 pi of turning, which a first closure after a full loop
  // must absorb; 0.25 rad is 2.7 sigma of that.
  double max_correction_rad = 0.25;
  // Repeated patterns: ICP restarted from this many guesses on each of two
  // rings (radius max_correction_m / 2 and max_correction_m) around the prior,
  // and from the prior turned by +-max_correction_rad, must not end in another
  // fit about as good; 0 switches the test off.
  int ambiguity_restarts = 8;
  double ambiguity_tolerance_m = 0.05;      // a restart ending this close agrees
  double ambiguity_tolerance_rad = 0.03;    // the replay calls a loop false beyond 5 deg (0.087 rad)
  double ambiguity_inlier_fraction = 0.85;  // of the solution's inlier ratio: a rival fit

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(icp_coarse_correspondence_m, "correspondence distance of the first ICP pass"));
    v(WB_FIELD(icp_fine_correspondence_m, "correspondence distance of the last ICP pass"));
    v(WB_FIELD(icp_max_iterations, "iterations per ICP pass"));
    v(WB_FIELD(inlier_distance_m, "a scan tip this close to the target fits"));
    v(WB_FIELD(min_inlier_ratio, "least fraction of the scan's tips that fit"));
    v(WB_FIELD(max_inlier_rmse_m, "largest RMS distance of the tips that fit"));
    v(WB_FIELD(max_correction_m, "largest correction of the guess's translation"));
    v(WB_FIELD(max_correction_rad, "largest correction of the guess's heading"));
    v(WB_FIELD(ambiguity_restarts, "ICP restarts per ring of the ambiguity test; 0: no test"));
    v(WB_FIELD(ambiguity_tolerance_m, "a restart ending this close to the fit agrees"));
    v(WB_FIELD(ambiguity_tolerance_rad, "a restart ending this close in heading agrees"));
    v(WB_FIELD(ambiguity_inlier_fraction, "fraction of the fit's inlier ratio that makes a rival"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

class LoopVerifier {
 public:
  explicit LoopVerifier(const VerificationOptions& options);

  // The scan's pose in the target's frame, registered from 'guess', if the
  // fit is verified; nothing if it is not.
  std::optional<Se2> Verify(const internal::Cloud& target_m, const internal::Cloud& scan_m, const Se2& guess) const;

 private:
  bool GoodFit(const internal::Icp2dResult& r) const;
  bool Plausible(const Se2& guess, const Se2& fit) const;
  bool Ambiguous(internal::ScanMatcher2d& matcher, const internal::Cloud& scan, const Se2& guess,
                 const internal::Icp2dResult& best) const;

  VerificationOptions options_;
  internal::Icp2dOptions icp_;
};

}  // namespace core
}  // namespace wb
