#pragma once

// Trajectory error metrics: the one module everything that scores a run uses.
//
//   1. AssociateByStamp      -- pair estimate poses with reference poses in time
//                               ([evo: evo/core/sync.py, associate_trajectories]).
//   2. ComputeThesisErrors   -- the thesis error protocol (section 3.3): planar
//                               RMSE (eq. 1) and centralized RMSE; per loop with
//                               ComputeThesisErrorsPerLoop; "difference in %"
//                               with ImprovementOverOdometryPercent.
//   3. ComputeApe/ComputeRpe -- evo's APE and RPE, translation part, metres
//                               ([evo: evo/core/metrics.py, evo/core/trajectory.py]), with evo's
//                               statistics.
//
// All error functions take a reference (ground truth) and an estimate of equal
// length whose pose i belong together (the output of AssociateByStamp), and
// throw std::invalid_argument on different lengths or no poses. Each also
// takes the pairs as PosePairs, read in passes: a replay keeps a long run's
// poses on disk (frame_poses.h), so its memory does not grow with the run.
// Both forms give the same numbers (one implementation).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "io/trajectory.h"

namespace wb {

// Pairs (reference pose i, estimate pose i) that can be read from the start as
// often as a metric needs: each pass calls ForEach once, visiting them in order.
class PosePairs {
 public:
  using Visitor = std::function<void(const StampedPose& reference, const StampedPose& estimate)>;
  virtual ~PosePairs() = default;
  virtual size_t size() const = 0;
  virtual void ForEach(const Visitor& visit) const = 0;
};

// Two trajectories of equal length held in memory, as PosePairs.
class TrajectoryPairs : public PosePairs {
 public:
  // Throws std::invalid_argument on different lengths or no poses; `who` names the caller.
  TrajectoryPairs(const Trajectory& reference, const Trajectory& estimate, const char* who);
  size_t size() const override { return reference_.size(); }
  void ForEach(const Visitor& visit) const override;

 private:
  const Trajectory& reference_;
  const Trajectory& estimate_;
};

// ---------------------------------------------------------------------------
// Association [evo: evo/core/sync.py]

struct AssociationOptions {
  // Largest accepted |t_reference - (t_estimate + offset)|; evo --t_max_diff default.
  double max_time_difference_s = 0.01;
  // Added to every estimate stamp before matching; evo --t_offset default.
  double estimate_time_offset_s = 0.0;

  bool IsValid(std::string* why) const;
};

// Pose i of 'reference' belongs to pose i of 'estimate'. Stamps are the
// original ones (without the offset).
struct AssociatedTrajectories {
  Trajectory reference;
  Trajectory estimate;
};

// evo sync.associate_trajectories(reference, estimate, max_diff, offset_2):
// every pose of the shorter trajectory (the estimate when both are equally
// long) is matched to the pose of the longer one with the nearest stamp
// (earliest on a tie, like numpy.argmin) and kept if the stamps differ by at
// most max_time_difference_s. Nearest neighbour, NOT one-to-one: a pose of the
// longer trajectory can be used twice. Pairs are in time order.
// The thesis (section 3.4) matched "positions with similar time stamps" the
// same way; the bench logs all trajectories on the ground-truth stamps, where
// this is exact equality.
// Throws std::invalid_argument if a trajectory is empty or not in time order,
// or an option is negative / not finite; std::runtime_error if no pose matches
// (evo SyncException).
AssociatedTrajectories AssociateByStamp(const Trajectory& reference, const Trajectory& estimate,
                                        const AssociationOptions& options = {});

// ---------------------------------------------------------------------------
// Statistics ([evo: evo/core/metrics.py, PE.get_statistic])

struct ErrorStatistics {
  double rmse_m = 0.0;    // sqrt(mean(e^2))
  double mean_m = 0.0;    // numpy.mean
  double median_m = 0.0;  // numpy.median: mean of the two middle values for even count
  double std_m = 0.0;     // numpy.std: population standard deviation (ddof = 0)
  double min_m = 0.0;
  double max_m = 0.0;
  double sse_m2 = 0.0;  // sum of e^2
  size_t count = 0;     // number of errors
};

// Throws std::invalid_argument on an empty list.
ErrorStatistics ComputeErrorStatistics(const std::vector<double>& errors_m);

// Errors that can be produced from the start as often as needed: each call
// hands every error, in the same order, to the callback.
using ErrorStream = std::function<void(const std::function<void(double)>&)>;

// The same statistics in passes over the errors, holding at most
// kMaxErrorsHeld of them: the median is found by narrowing a histogram until
// the values around the middle rank fit, then selecting among them, so it is
// exact. Throws std::invalid_argument when there is no error.
ErrorStatistics ComputeStreamedErrorStatistics(const ErrorStream& errors_m);
constexpr size_t kMaxErrorsHeld = size_t{1} << 16;

// ---------------------------------------------------------------------------
// Thesis error protocol (thesis section 3.3)

struct ThesisErrors {
  // Eq. 1: sqrt( sum_i [(x1_i - x2_i)^2 + (y1_i - y2_i)^2] / n ), reference
  // (x1, y1) against estimate (x2, y2) over the n associated poses; z and
  // orientation are ignored. (Eq. 1 is printed with sum_{i=0}^{n}; its text
  // says "n is number of positions", so the mean is over n terms.)
  double rmse_m = 0.0;
  // Eq. 1 after each path has been shifted so that its own (x, y) centroid is
  // at the origin (thesis Figure 14: "centers of all the paths coincided at a
  // single point"). Centroids are taken over the associated poses, so both
  // are means over the same instants. This is the xy RMSE after the best
  // translation-only alignment, hence never above rmse_m; it measures shape.
  double centralized_rmse_m = 0.0;
  size_t count = 0;  // n
};

ThesisErrors ComputeThesisErrors(const Trajectory& reference, const Trajectory& estimate);

// Thesis "Difference in %" (section 4.1.1):
//   (odometry error - estimate error) / odometry error * 100.
// Positive: the estimate (SLAM) is better than odometry. Throws
// std::invalid_argument unless odometry_error_m > 0 and both are finite.
double ImprovementOverOdometryPercent(double odometry_error_m, double estimate_error_m);

struct LoopErrors {
  double end_stamp_s = 0.0;  // the loop's boundary as passed in
  // Over the path from the start to the end of this loop. This is what the
  // thesis tables report per loop ("1. loop" ... "Final loop", Appendices 2-9,
  // Table 4): its assessment software "evaluate[d] the error at the end of
  // each loop of a track" (conclusion), and the last loop's value is the
  // "paths error in the end of the track" (Appendices 10-13). (The thesis
  // scored the SLAM path as it stood at that moment; passing the final path
  // evaluates today's estimate of the earlier loops.)
  ThesisErrors up_to_loop_end;
  // Over this loop alone (poses after the previous loop's end), centroids
  // taken over this loop. Not in the thesis; shows where the error arises.
  ThesisErrors loop_only;
};

// Splits the associated pairs by reference stamp at 'loop_end_stamps_s'
// (strictly increasing): loop k holds the poses with stamp in
// (loop_end_stamps_s[k-1], loop_end_stamps_s[k]], loop 0 everything up to and
// including loop_end_stamps_s[0]. Poses after the last end are not scored.
// Throws std::invalid_argument if the ends are empty, not finite, not
// increasing, or a loop holds no pose.
std::vector<LoopErrors> ComputeThesisErrorsPerLoop(const Trajectory& reference,
                                                   const Trajectory& estimate,
                                                   const std::vector<double>& loop_end_stamps_s);
// The same over pairs in time order, in two passes.
std::vector<LoopErrors> ComputeThesisErrorsPerLoop(const PosePairs& pairs, const std::vector<double>& loop_end_stamps_s);

// ---------------------------------------------------------------------------
// evo APE, translation part [evo: evo/core/metrics.py, evo/core/trajectory.py]

enum class Alignment {
  kNone,  // evo default: errors in the frames as given
  kSe3,   // evo -a: Umeyama rotation + translation on the 3-D positions
  kSe2,   // planar Umeyama on (x, y): rotation about z + (x, y) translation, z
          // untouched (rpg's "posyaw" without the z shift); not in evo
};

struct ApeOptions {
  Alignment alignment = Alignment::kNone;
  // With kSe3: Sim(3) (evo -a -s); with kSe2: Sim(2). Scale applies to
  // positions only. Not allowed with kNone (evo's scale-only mode is not
  // offered).
  bool correct_scale = false;
  // evo --project_to_plane xy: z of both positions set to 0 after alignment,
  // so errors are planar. With kNone this gives thesis eq. 1 per pose.
  bool project_to_xy = false;

  bool IsValid(std::string* why) const;
};

struct ApeResult {
  ErrorStatistics stats;
  std::vector<double> errors_m;  // ||aligned estimate position - reference position|| per pair
  // Alignment applied to the estimate: p -> scale * R * p + t with
  // [R t] = T_reference_estimate (identity / 1 without alignment).
  Eigen::Isometry3d T_reference_estimate = Eigen::Isometry3d::Identity();
  double scale = 1.0;
};

// evo APE(PoseRelation.translation_part) after the requested alignment, which
// is fitted on all pairs (evo --n_to_align -1). Umeyama alignment [umeyama1991] uses
// Eigen::umeyama, mapping the estimate onto the reference.
// Throws std::invalid_argument if correct_scale is set without alignment, and
// std::runtime_error if the positions are degenerate for the alignment (fewer
// than 3 non-collinear points for kSe3, 2 distinct points for kSe2; evo's
// GeometryException).
ApeResult ComputeApe(const Trajectory& reference, const Trajectory& estimate,
                     const ApeOptions& options = {});
// The same over streamed pairs, without ApeResult::errors_m (left empty).
ApeResult ComputeApe(const PosePairs& pairs, const ApeOptions& options = {});

// ---------------------------------------------------------------------------
// evo RPE, translation part [evo: evo/core/metrics.py]

struct RpeOptions {
  // Index distance of a pose pair: evo --delta 1 --delta_unit f (defaults).
  int delta_frames = 1;
  // false: pairs (0, d), (d, 2d), ...; true: (i, i + d) for every i (evo --all_pairs).
  bool all_pairs = false;

  bool IsValid(std::string* why) const;
};

struct RpeResult {
  ErrorStatistics stats;
  std::vector<double> errors_m;  // one per pose pair, in pair order
};

// For each pair (i, j): E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j) with Q the
// reference and P the estimate, error = ||translation(E)||. Alignment is not
// offered: a rigid transform of the estimate does not change P_i^-1 P_j.
// Throws std::invalid_argument if delta_frames < 1 or no pair fits (evo
// FilterException).
RpeResult ComputeRpe(const Trajectory& reference, const Trajectory& estimate,
                     const RpeOptions& options = {});
// The same over streamed pairs, without RpeResult::errors_m (left empty);
// holds delta_frames + 1 pairs.
RpeResult ComputeRpe(const PosePairs& pairs, const RpeOptions& options = {});

}  // namespace wb
