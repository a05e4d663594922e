#include "replay/metrics.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wb {
namespace {

// Singular values of the Umeyama covariance below this fraction of the
// largest count as zero when checking its rank (evo counts values > machine
// epsilon in absolute terms; relative is independent of the units).
constexpr double kRelativeRankTolerance = 1e-12;

void CheckPairs(const Trajectory& reference, const Trajectory& estimate, const char* who) {
  if (reference.size() != estimate.size()) {
    throw std::invalid_argument(std::string(who) + ": reference has " +
                                std::to_string(reference.size()) + " poses, estimate " +
                                std::to_string(estimate.size()) +
                                "; expected equal lengths (associate first with AssociateByStamp)");
  }
  if (reference.empty()) {
    throw std::invalid_argument(std::string(who) + ": no poses; expected at least one pair");
  }
}

void CheckTimeOrder(const Trajectory& trajectory, const char* name) {
  for (size_t i = 0; i < trajectory.size(); ++i) {
    if (!std::isfinite(trajectory[i].stamp_s) ||
        (i > 0 && trajectory[i].stamp_s < trajectory[i - 1].stamp_s)) {
      throw std::invalid_argument(std::string("AssociateByStamp: ") + name + " pose " +
                                  std::to_string(i) +
                                  " has a non-finite or earlier stamp than the pose before; "
                                  "expected finite, non-decreasing stamps");
    }
  }
}

// Index in 'stamps_s' (non-decreasing) of the value nearest to 'target_s',
// the first one on a tie, as numpy.argmin(|stamps - target|) in evo's
// matching_time_indices; 'distance_s' receives that |difference|.
size_t NearestIndex(const std::vector<double>& stamps_s, double target_s, double& distance_s) {
  // First stamp >= target; the nearest is it or the one before.
  const auto at_or_after = std::lower_bound(stamps_s.begin(), stamps_s.end(), target_s);
  size_t best = static_cast<size_t>(at_or_after - stamps_s.begin());
  if (best == stamps_s.size()) {
    --best;
  } else if (best > 0 &&
             std::abs(stamps_s[best - 1] - target_s) <= std::abs(stamps_s[best] - target_s)) {
    --best;
  }
  // Equal values (stamps that became equal when the offset was added) tie:
  // numpy.argmin picks the first.
  while (best > 0 && stamps_s[best - 1] == stamps_s[best]) --best;
  distance_s = std::abs(stamps_s[best] - target_s);
  return best;
}

// Fits p_reference ~ scale * R * p_estimate + t (Umeyama 1991, eqs. 34-43)
// over the columns of 'estimate' and 'reference' (m x n, one point per
// column, m = 2 or 3) with Eigen::umeyama. Returns [scale*R t; 0 1].
// Dynamic-size matrices: with fixed 2-D sizes GCC 12 warns (a false positive,
// -Wstringop-overread) inside Eigen's vectorised Umeyama.
Eigen::MatrixXd Umeyama(const Eigen::MatrixXd& estimate, const Eigen::MatrixXd& reference,
                        bool with_scale) {
  const Eigen::Index m = estimate.rows();
  // Eigen::umeyama has no degeneracy check (evaluation.md section 8): the fit
  // is unique only if rank(Sigma_xy) >= m - 1 (eq. 38 covariance).
  const Eigen::MatrixXd x = estimate.colwise() - estimate.rowwise().mean();
  const Eigen::MatrixXd y = reference.colwise() - reference.rowwise().mean();
  const Eigen::MatrixXd covariance = y * x.transpose() / double(x.cols());
  const Eigen::VectorXd singular_values =
      Eigen::JacobiSVD<Eigen::MatrixXd>(covariance).singularValues();
  Eigen::Index rank = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    if (singular_values(k) > kRelativeRankTolerance * singular_values(0)) ++rank;
  }
  if (rank < m - 1) {
    throw std::runtime_error(
        "ComputeApe: Umeyama alignment in " + std::to_string(m) +
        "-D is degenerate (covariance rank " + std::to_string(rank) + "); expected at least " +
        (m == 3 ? std::string("3 non-collinear") : std::string("2 distinct")) + " positions");
  }
  // Pitfall: with_scaling defaults to true (Sim) in Eigen; always pass it.
  return Eigen::umeyama(estimate, reference, with_scale);
}

}  // namespace

AssociatedTrajectories AssociateByStamp(const Trajectory& reference, const Trajectory& estimate,
                                        const AssociationOptions& options) {
  if (reference.empty() || estimate.empty()) {
    throw std::invalid_argument("AssociateByStamp: reference has " +
                                std::to_string(reference.size()) + " poses, estimate " +
                                std::to_string(estimate.size()) + "; expected both non-empty");
  }
  if (!(options.max_time_difference_s >= 0.0) || !std::isfinite(options.max_time_difference_s) ||
      !std::isfinite(options.estimate_time_offset_s)) {
    throw std::invalid_argument(
        "AssociateByStamp: max_time_difference_s " + std::to_string(options.max_time_difference_s) +
        ", estimate_time_offset_s " + std::to_string(options.estimate_time_offset_s) +
        "; expected a finite difference >= 0 and a finite offset");
  }
  CheckTimeOrder(reference, "reference");
  CheckTimeOrder(estimate, "estimate");

  // evo: search from the shorter trajectory into the longer one; the offset
  // is added to the longer one's stamps, so its sign flips when the longer
  // one is the reference.
  const bool estimate_longer = estimate.size() > reference.size();
  const Trajectory& shorter = estimate_longer ? reference : estimate;
  const Trajectory& longer = estimate_longer ? estimate : reference;
  const double longer_offset_s =
      estimate_longer ? options.estimate_time_offset_s : -options.estimate_time_offset_s;
  std::vector<double> longer_stamps_s;
  longer_stamps_s.reserve(longer.size());
  for (const StampedPose& pose : longer) longer_stamps_s.push_back(pose.stamp_s + longer_offset_s);

  AssociatedTrajectories pairs;
  for (const StampedPose& short_pose : shorter) {
    double distance_s = 0.0;
    const size_t k = NearestIndex(longer_stamps_s, short_pose.stamp_s, distance_s);
    if (distance_s > options.max_time_difference_s) continue;
    pairs.reference.push_back(estimate_longer ? short_pose : longer[k]);
    pairs.estimate.push_back(estimate_longer ? longer[k] : short_pose);
  }
  if (pairs.reference.empty()) {
    throw std::runtime_error(
        "AssociateByStamp: no matching stamps between reference [" +
        std::to_string(reference.front().stamp_s) + ", " +
        std::to_string(reference.back().stamp_s) + "] s and estimate [" +
        std::to_string(estimate.front().stamp_s) + ", " + std::to_string(estimate.back().stamp_s) +
        "] s with max_time_difference_s " + std::to_string(options.max_time_difference_s) +
        " and estimate_time_offset_s " + std::to_string(options.estimate_time_offset_s) +
        "; expected overlapping time bases");
  }
  return pairs;
}

ErrorStatistics ComputeErrorStatistics(const std::vector<double>& errors_m) {
  if (errors_m.empty()) {
    throw std::invalid_argument("ComputeErrorStatistics: no errors; expected at least one");
  }
  const double n = static_cast<double>(errors_m.size());
  ErrorStatistics stats;
  stats.count = errors_m.size();
  double sum = 0.0;
  for (double e : errors_m) {
    sum += e;
    stats.sse_m2 += e * e;
  }
  stats.mean_m = sum / n;
  stats.rmse_m = std::sqrt(stats.sse_m2 / n);
  // Two-pass population variance, as numpy.std computes it.
  double squared_deviations = 0.0;
  for (double e : errors_m) squared_deviations += (e - stats.mean_m) * (e - stats.mean_m);
  stats.std_m = std::sqrt(squared_deviations / n);
  const auto [min_it, max_it] = std::minmax_element(errors_m.begin(), errors_m.end());
  stats.min_m = *min_it;
  stats.max_m = *max_it;

  std::vector<double> sorted = errors_m;
  const size_t middle = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + middle, sorted.end());
  stats.median_m = sorted[middle];
  if (sorted.size() % 2 == 0) {
    // The lower middle value is the largest of the lower half.
    const double lower = *std::max_element(sorted.begin(), sorted.begin() + middle);
    stats.median_m = (lower + stats.median_m) / 2.0;
  }
  return stats;
}

namespace {

// Eq. 1 and the centralized RMSE over the pairs [begin, end) (ascending, non-empty).
ThesisErrors ThesisErrorsOver(const Trajectory& reference, const Trajectory& estimate, size_t begin, size_t end) {
  const size_t n = end - begin;
  Eigen::Vector2d reference_centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimate_centroid = Eigen::Vector2d::Zero();
  for (size_t i = begin; i < end; ++i) {
    reference_centroid += reference[i].T_world_robot.translation().head<2>();
    estimate_centroid += estimate[i].T_world_robot.translation().head<2>();
  }
  reference_centroid /= double(n);
  estimate_centroid /= double(n);

  double sum_squared = 0.0, sum_squared_centralized = 0.0;
  for (size_t i = begin; i < end; ++i) {
    const Eigen::Vector2d p1 = reference[i].T_world_robot.translation().head<2>();
    const Eigen::Vector2d p2 = estimate[i].T_world_robot.translation().head<2>();
    sum_squared += (p1 - p2).squaredNorm();
    sum_squared_centralized += ((p1 - reference_centroid) - (p2 - estimate_centroid)).squaredNorm();
  }
  ThesisErrors errors;
  errors.count = n;
  errors.rmse_m = std::sqrt(sum_squared / double(n));
  errors.centralized_rmse_m = std::sqrt(sum_squared_centralized / double(n));
  return errors;
}

}  // namespace

ThesisErrors ComputeThesisErrors(const Trajectory& reference, const Trajectory& estimate) {
  CheckPairs(reference, estimate, "ComputeThesisErrors");
  return ThesisErrorsOver(reference, estimate, 0, reference.size());
}

double ImprovementOverOdometryPercent(double odometry_error_m, double estimate_error_m) {
  if (!(odometry_error_m > 0.0) || !std::isfinite(odometry_error_m) ||
      !std::isfinite(estimate_error_m)) {
    throw std::invalid_argument(
        "ImprovementOverOdometryPercent: odometry error " + std::to_string(odometry_error_m) +
        " m, estimate error " + std::to_string(estimate_error_m) +
        " m; expected a finite odometry error > 0 and a finite estimate error");
  }
  return (odometry_error_m - estimate_error_m) / odometry_error_m * 100.0;
}

std::vector<LoopErrors> ComputeThesisErrorsPerLoop(const Trajectory& reference,
                                                   const Trajectory& estimate,
                                                   const std::vector<double>& loop_end_stamps_s) {
  CheckPairs(reference, estimate, "ComputeThesisErrorsPerLoop");
  if (loop_end_stamps_s.empty()) {
    throw std::invalid_argument(
        "ComputeThesisErrorsPerLoop: no loop end stamps; expected one per loop");
  }
  std::vector<LoopErrors> loops;
  size_t loop_begin = 0;  // first pair of the current loop
  for (size_t k = 0; k < loop_end_stamps_s.size(); ++k) {
    const double end_s = loop_end_stamps_s[k];
    if (!std::isfinite(end_s) || (k > 0 && !(end_s > loop_end_stamps_s[k - 1]))) {
      throw std::invalid_argument("ComputeThesisErrorsPerLoop: loop " + std::to_string(k) +
                                  " end stamp " + std::to_string(end_s) +
                                  " s; expected finite, strictly increasing loop end stamps");
    }
    size_t loop_end = loop_begin;  // one past the last pair of this loop
    while (loop_end < reference.size() && reference[loop_end].stamp_s <= end_s) ++loop_end;
    if (loop_end == loop_begin) {
      throw std::invalid_argument("ComputeThesisErrorsPerLoop: loop " + std::to_string(k) +
                                  " (up to " + std::to_string(end_s) +
                                  " s) holds no associated pose; expected at least one");
    }
    LoopErrors loop;
    loop.end_stamp_s = end_s;
    loop.up_to_loop_end = ThesisErrorsOver(reference, estimate, 0, loop_end);
    loop.loop_only = ThesisErrorsOver(reference, estimate, loop_begin, loop_end);
    loops.push_back(loop);
    loop_begin = loop_end;
  }
  return loops;
}

ApeResult ComputeApe(const Trajectory& reference, const Trajectory& estimate,
                     const ApeOptions& options) {
  CheckPairs(reference, estimate, "ComputeApe");
  if (options.correct_scale && options.alignment == Alignment::kNone) {
    throw std::invalid_argument(
        "ComputeApe: correct_scale without alignment (evo's scale-only mode) is not offered; "
        "expected alignment kSe3 or kSe2 with correct_scale");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(reference.size());
  Eigen::Matrix3Xd reference_m(3, n), estimate_m(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    reference_m.col(i) = reference[i].T_world_robot.translation();
    estimate_m.col(i) = estimate[i].T_world_robot.translation();
  }

  ApeResult result;
  if (options.alignment == Alignment::kSe3) {
    const Eigen::MatrixXd sim3 = Umeyama(estimate_m, reference_m, options.correct_scale);
    // Columns of scale*R have length scale.
    result.scale = sim3.block<3, 1>(0, 0).norm();
    result.T_reference_estimate.linear() = sim3.block<3, 3>(0, 0) / result.scale;
    result.T_reference_estimate.translation() = sim3.block<3, 1>(0, 3);
  } else if (options.alignment == Alignment::kSe2) {
    const Eigen::MatrixXd sim2 =
        Umeyama(estimate_m.topRows<2>(), reference_m.topRows<2>(), options.correct_scale);
    result.scale = sim2.block<2, 1>(0, 0).norm();
    result.T_reference_estimate.linear().topLeftCorner<2, 2>() =
        sim2.block<2, 2>(0, 0) / result.scale;
    result.T_reference_estimate.translation().head<2>() = sim2.block<2, 1>(0, 2);
  }

  std::vector<double>& errors_m = result.errors_m;
  errors_m.reserve(reference.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Vector3d aligned =
        result.T_reference_estimate.linear() * (result.scale * estimate_m.col(i)) +
        result.T_reference_estimate.translation();
    Eigen::Vector3d difference = aligned - reference_m.col(i);
    if (options.project_to_xy) difference.z() = 0.0;
    errors_m.push_back(difference.norm());
  }
  result.stats = ComputeErrorStatistics(errors_m);
  return result;
}

RpeResult ComputeRpe(const Trajectory& reference, const Trajectory& estimate,
                     const RpeOptions& options) {
  CheckPairs(reference, estimate, "ComputeRpe");
  if (options.delta_frames < 1) {
    throw std::invalid_argument("ComputeRpe: delta_frames " + std::to_string(options.delta_frames) +
                                "; expected >= 1");
  }
  // evo filters.filter_pairs_by_index.
  const size_t delta = static_cast<size_t>(options.delta_frames);
  const size_t step = options.all_pairs ? 1 : delta;
  RpeResult result;
  for (size_t i = 0; i + delta < reference.size(); i += step) {
    const size_t j = i + delta;
    const Eigen::Isometry3d Q_rel =
        reference[i].T_world_robot.inverse() * reference[j].T_world_robot;
    const Eigen::Isometry3d P_rel = estimate[i].T_world_robot.inverse() * estimate[j].T_world_robot;
    result.errors_m.push_back((Q_rel.inverse() * P_rel).translation().norm());
  }
  if (result.errors_m.empty()) {
    throw std::invalid_argument(
        "ComputeRpe: " + std::to_string(reference.size()) + " poses give no pair at delta_frames " +
        std::to_string(options.delta_frames) + "; expected more than delta_frames poses");
  }
  result.stats = ComputeErrorStatistics(result.errors_m);
  return result;
}

}  // namespace wb
