#include "replay/metrics.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <deque>
#include <limits>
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

// Fits p_reference ~ scale * R * p_estimate + t (Umeyama 1991, eqs. 34-43) over
// the first m coordinates (m = 2 or 3) of the pairs' positions, in two passes
// (means, then covariance). Returns [scale*R t; 0 1] as an (m+1)x(m+1) matrix.
Eigen::MatrixXd Umeyama(const PosePairs& pairs, Eigen::Index m, bool with_scale) {
  const double n = static_cast<double>(pairs.size());
  Eigen::VectorXd estimate_mean = Eigen::VectorXd::Zero(m), reference_mean = Eigen::VectorXd::Zero(m);
  pairs.ForEach([&](const StampedPose& reference, const StampedPose& estimate) {
    estimate_mean += estimate.T_world_robot.translation().head(m);
    reference_mean += reference.T_world_robot.translation().head(m);
  });
  estimate_mean /= n;
  reference_mean /= n;
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(m, m);  // eq. 38
  double estimate_variance = 0.0;                            // eq. 36
  pairs.ForEach([&](const StampedPose& reference, const StampedPose& estimate) {
    const Eigen::VectorXd x = estimate.T_world_robot.translation().head(m) - estimate_mean;
    const Eigen::VectorXd y = reference.T_world_robot.translation().head(m) - reference_mean;
    covariance += y * x.transpose();
    estimate_variance += x.squaredNorm();
  });
  covariance /= n;
  estimate_variance /= n;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // The fit is unique only if rank(Sigma_xy) >= m - 1 [umeyama1991].
  Eigen::Index rank = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    if (svd.singularValues()(k) > kRelativeRankTolerance * svd.singularValues()(0)) ++rank;
  }
  if (rank < m - 1) {
    throw std::runtime_error(
        "ComputeApe: Umeyama alignment in " + std::to_string(m) +
        "-D is degenerate (covariance rank " + std::to_string(rank) + "); expected at least " +
        (m == 3 ? std::string("3 non-collinear") : std::string("2 distinct")) + " positions");
  }
  // Eqs. 39-43: a reflection in U V^T is undone on the smallest singular value.
  Eigen::VectorXd S = Eigen::VectorXd::Ones(m);
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(m - 1) = -1.0;
  const Eigen::MatrixXd R = svd.matrixU() * S.asDiagonal() * svd.matrixV().transpose();
  const double scale = with_scale ? svd.singularValues().dot(S) / estimate_variance : 1.0;
  Eigen::MatrixXd similarity = Eigen::MatrixXd::Identity(m + 1, m + 1);
  similarity.topLeftCorner(m, m) = scale * R;
  similarity.topRightCorner(m, 1) = reference_mean - scale * R * estimate_mean;
  return similarity;
}

// The value of 0-based rank `rank` in ascending order among the `count`
// errors, all finite and in [lo, hi]. Narrows [lo, hi] to the histogram bin
// holding the rank (bins are contiguous value ranges, as the bin index is
// monotone in the value) until the errors in it can be held.
double ValueAtRank(const ErrorStream& errors, size_t rank, double lo, double hi, size_t count) {
  constexpr int kBins = 4096;
  size_t below = 0;
  while (count > kMaxErrorsHeld && lo < hi) {
    std::vector<size_t> counts(kBins, 0);
    std::vector<double> bin_min(kBins, hi), bin_max(kBins, lo);
    size_t below_lo = 0;
    errors([&](double e) {
      if (e < lo) ++below_lo;
      if (e < lo || e > hi) return;
      const size_t b = std::min<size_t>(kBins - 1, static_cast<size_t>((e - lo) / (hi - lo) * kBins));
      ++counts[b];
      bin_min[b] = std::min(bin_min[b], e);
      bin_max[b] = std::max(bin_max[b], e);
    });
    below = below_lo;
    size_t b = 0;
    while (below + counts[b] <= rank) below += counts[b++];
    lo = bin_min[b];
    hi = bin_max[b];
    count = counts[b];
  }
  if (lo == hi) return lo;
  std::vector<double> held;
  held.reserve(count);
  errors([&](double e) {
    if (e >= lo && e <= hi) held.push_back(e);
  });
  const auto at = held.begin() + static_cast<std::ptrdiff_t>(rank - below);
  std::nth_element(held.begin(), at, held.end());
  return *at;
}

// Eq. 1 and the centralized RMSE from the start to each end in `ends_s`, and
// over each loop alone, in two passes (centroids, then squared errors). A pair
// belongs to the first loop whose end is at or after its stamp; pairs after
// the last end are not scored. Ends are not checked here.
std::vector<LoopErrors> ThesisErrorsPerLoop(const PosePairs& pairs, const std::vector<double>& ends_s) {
  struct Sums {
    Eigen::Vector2d reference = Eigen::Vector2d::Zero();
    Eigen::Vector2d estimate = Eigen::Vector2d::Zero();
    size_t n = 0;
    void Add(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
      reference += p1;
      estimate += p2;
      ++n;
    }
  };
  const size_t loops = ends_s.size();
  const auto xy = [](const StampedPose& pose) -> Eigen::Vector2d { return pose.T_world_robot.translation().head<2>(); };
  std::vector<Sums> up_to(loops), only(loops);
  Sums running;
  size_t loop = 0;
  pairs.ForEach([&](const StampedPose& reference, const StampedPose& estimate) {
    for (; loop < loops && reference.stamp_s > ends_s[loop]; ++loop) up_to[loop] = running;
    if (loop == loops) return;
    running.Add(xy(reference), xy(estimate));
    only[loop].Add(xy(reference), xy(estimate));
  });
  for (; loop < loops; ++loop) up_to[loop] = running;
  for (size_t k = 0; k < loops; ++k) {
    if (only[k].n == 0) {
      throw std::invalid_argument("ComputeThesisErrorsPerLoop: loop " + std::to_string(k) + " (up to " +
                                  std::to_string(ends_s[k]) + " s) holds no associated pose; expected at least one");
    }
  }
  // The centroids as the paths' means (thesis Figure 14), then the squared errors.
  struct Centroids {
    Eigen::Vector2d reference, estimate;
    explicit Centroids(const Sums& s) : reference(s.reference / double(s.n)), estimate(s.estimate / double(s.n)) {}
  };
  std::vector<Centroids> up_to_centroids, only_centroids;
  for (size_t k = 0; k < loops; ++k) {
    up_to_centroids.emplace_back(up_to[k]);
    only_centroids.emplace_back(only[k]);
  }
  struct Squares {
    double sum = 0.0, centralized = 0.0;
    void Add(const Centroids& c, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, double d2) {
      sum += d2;
      centralized += ((p1 - c.reference) - (p2 - c.estimate)).squaredNorm();
    }
  };
  std::vector<Squares> up_to_squares(loops), only_squares(loops);
  loop = 0;
  pairs.ForEach([&](const StampedPose& reference, const StampedPose& estimate) {
    while (loop < loops && reference.stamp_s > ends_s[loop]) ++loop;
    if (loop == loops) return;
    const Eigen::Vector2d p1 = xy(reference), p2 = xy(estimate);
    const double d2 = (p1 - p2).squaredNorm();
    for (size_t k = loop; k < loops; ++k) up_to_squares[k].Add(up_to_centroids[k], p1, p2, d2);
    only_squares[loop].Add(only_centroids[loop], p1, p2, d2);
  });
  const auto errors = [](const Squares& q, size_t n) {
    ThesisErrors e;
    e.count = n;
    e.rmse_m = std::sqrt(q.sum / double(n));
    e.centralized_rmse_m = std::sqrt(q.centralized / double(n));
    return e;
  };
  std::vector<LoopErrors> result(loops);
  for (size_t k = 0; k < loops; ++k) {
    result[k].end_stamp_s = ends_s[k];
    result[k].up_to_loop_end = errors(up_to_squares[k], up_to[k].n);
    result[k].loop_only = errors(only_squares[k], only[k].n);
  }
  return result;
}

// The APE of one pair after `alignment` (ApeResult's transform and scale).
double ApeError(const ApeResult& alignment, bool project_to_xy, const StampedPose& reference,
                const StampedPose& estimate) {
  const Eigen::Vector3d aligned = alignment.T_reference_estimate.linear() *
                                      (alignment.scale * estimate.T_world_robot.translation()) +
                                  alignment.T_reference_estimate.translation();
  Eigen::Vector3d difference = aligned - reference.T_world_robot.translation();
  if (project_to_xy) difference.z() = 0.0;
  return difference.norm();
}

// The pairs (i, i + delta) of evo's filters.filter_pairs_by_index, visited as
// (reference_i, reference_j, estimate_i, estimate_j), holding delta + 1 poses.
void ForEachRpePair(const PosePairs& pairs, const RpeOptions& options,
                    const std::function<void(const Eigen::Isometry3d&, const Eigen::Isometry3d&,
                                             const Eigen::Isometry3d&, const Eigen::Isometry3d&)>& visit) {
  const size_t delta = static_cast<size_t>(options.delta_frames);
  const size_t step = options.all_pairs ? 1 : delta;
  std::deque<std::pair<Eigen::Isometry3d, Eigen::Isometry3d>> window;  // (reference, estimate) of j - delta .. j
  size_t j = 0;
  pairs.ForEach([&](const StampedPose& reference, const StampedPose& estimate) {
    window.emplace_back(reference.T_world_robot, estimate.T_world_robot);
    if (window.size() > delta + 1) window.pop_front();
    if (j >= delta && (j - delta) % step == 0) {
      visit(window.front().first, window.back().first, window.front().second, window.back().second);
    }
    ++j;
  });
}

double RpeError(const Eigen::Isometry3d& Q_i, const Eigen::Isometry3d& Q_j, const Eigen::Isometry3d& P_i,
                const Eigen::Isometry3d& P_j) {
  const Eigen::Isometry3d Q_rel = Q_i.inverse() * Q_j;
  const Eigen::Isometry3d P_rel = P_i.inverse() * P_j;
  return (Q_rel.inverse() * P_rel).translation().norm();
}

}  // namespace

AssociatedTrajectories AssociateByStamp(const Trajectory& reference, const Trajectory& estimate,
                                        const AssociationOptions& options) {
  if (reference.empty() || estimate.empty()) {
    throw std::invalid_argument("AssociateByStamp: reference has " +
                                std::to_string(reference.size()) + " poses, estimate " +
                                std::to_string(estimate.size()) + "; expected both non-empty");
  }
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("AssociateByStamp: " + why);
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

TrajectoryPairs::TrajectoryPairs(const Trajectory& reference, const Trajectory& estimate, const char* who)
    : reference_(reference), estimate_(estimate) {
  CheckPairs(reference, estimate, who);
}

void TrajectoryPairs::ForEach(const Visitor& visit) const {
  for (size_t i = 0; i < reference_.size(); ++i) visit(reference_[i], estimate_[i]);
}

ErrorStatistics ComputeErrorStatistics(const std::vector<double>& errors_m) {
  return ComputeStreamedErrorStatistics([&errors_m](const std::function<void(double)>& visit) {
    for (double e : errors_m) visit(e);
  });
}

ErrorStatistics ComputeStreamedErrorStatistics(const ErrorStream& errors_m) {
  ErrorStatistics stats;
  double sum = 0.0;
  stats.min_m = std::numeric_limits<double>::infinity();
  stats.max_m = -std::numeric_limits<double>::infinity();
  errors_m([&](double e) {
    if (!std::isfinite(e)) {
      throw std::invalid_argument("ComputeErrorStatistics: error " + std::to_string(stats.count) + " is " +
                                  std::to_string(e) + "; expected finite errors");
    }
    ++stats.count;
    sum += e;
    stats.sse_m2 += e * e;
    stats.min_m = std::min(stats.min_m, e);
    stats.max_m = std::max(stats.max_m, e);
  });
  if (stats.count == 0) {
    throw std::invalid_argument("ComputeErrorStatistics: no errors; expected at least one");
  }
  const double n = static_cast<double>(stats.count);
  stats.mean_m = sum / n;
  stats.rmse_m = std::sqrt(stats.sse_m2 / n);
  // Two-pass population variance, as numpy.std computes it.
  double squared_deviations = 0.0;
  errors_m([&](double e) { squared_deviations += (e - stats.mean_m) * (e - stats.mean_m); });
  stats.std_m = std::sqrt(squared_deviations / n);
  // numpy.median: the middle value, or the mean of the two middle values.
  const size_t middle = stats.count / 2;
  stats.median_m = ValueAtRank(errors_m, middle, stats.min_m, stats.max_m, stats.count);
  if (stats.count % 2 == 0) {
    stats.median_m = (ValueAtRank(errors_m, middle - 1, stats.min_m, stats.max_m, stats.count) + stats.median_m) / 2.0;
  }
  return stats;
}

ThesisErrors ComputeThesisErrors(const Trajectory& reference, const Trajectory& estimate) {
  const TrajectoryPairs pairs(reference, estimate, "ComputeThesisErrors");
  return ThesisErrorsPerLoop(pairs, {std::numeric_limits<double>::infinity()}).front().up_to_loop_end;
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
  return ComputeThesisErrorsPerLoop(TrajectoryPairs(reference, estimate, "ComputeThesisErrorsPerLoop"),
                                    loop_end_stamps_s);
}

std::vector<LoopErrors> ComputeThesisErrorsPerLoop(const PosePairs& pairs, const std::vector<double>& loop_end_stamps_s) {
  if (pairs.size() == 0) {
    throw std::invalid_argument("ComputeThesisErrorsPerLoop: no poses; expected at least one pair");
  }
  if (loop_end_stamps_s.empty()) {
    throw std::invalid_argument(
        "ComputeThesisErrorsPerLoop: no loop end stamps; expected one per loop");
  }
  for (size_t k = 0; k < loop_end_stamps_s.size(); ++k) {
    const double end_s = loop_end_stamps_s[k];
    if (!std::isfinite(end_s) || (k > 0 && !(end_s > loop_end_stamps_s[k - 1]))) {
      throw std::invalid_argument("ComputeThesisErrorsPerLoop: loop " + std::to_string(k) +
                                  " end stamp " + std::to_string(end_s) +
                                  " s; expected finite, strictly increasing loop end stamps");
    }
  }
  return ThesisErrorsPerLoop(pairs, loop_end_stamps_s);
}

ApeResult ComputeApe(const Trajectory& reference, const Trajectory& estimate,
                     const ApeOptions& options) {
  const TrajectoryPairs pairs(reference, estimate, "ComputeApe");
  ApeResult result = ComputeApe(pairs, options);
  result.errors_m.reserve(reference.size());
  pairs.ForEach([&](const StampedPose& r, const StampedPose& e) {
    result.errors_m.push_back(ApeError(result, options.project_to_xy, r, e));
  });
  return result;
}

ApeResult ComputeApe(const PosePairs& pairs, const ApeOptions& options) {
  if (pairs.size() == 0) throw std::invalid_argument("ComputeApe: no poses; expected at least one pair");
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ComputeApe: " + why);
  ApeResult result;
  if (options.alignment != Alignment::kNone) {
    const Eigen::Index m = options.alignment == Alignment::kSe3 ? 3 : 2;
    const Eigen::MatrixXd similarity = Umeyama(pairs, m, options.correct_scale);
    // Columns of scale*R have length scale.
    result.scale = similarity.col(0).head(m).norm();
    result.T_reference_estimate.linear().topLeftCorner(m, m) = similarity.topLeftCorner(m, m) / result.scale;
    result.T_reference_estimate.translation().head(m) = similarity.topRightCorner(m, 1);
  }
  result.stats = ComputeStreamedErrorStatistics([&](const std::function<void(double)>& visit) {
    pairs.ForEach([&](const StampedPose& r, const StampedPose& e) {
      visit(ApeError(result, options.project_to_xy, r, e));
    });
  });
  return result;
}

RpeResult ComputeRpe(const Trajectory& reference, const Trajectory& estimate,
                     const RpeOptions& options) {
  const TrajectoryPairs pairs(reference, estimate, "ComputeRpe");
  RpeResult result = ComputeRpe(pairs, options);
  ForEachRpePair(pairs, options, [&](const auto& Q_i, const auto& Q_j, const auto& P_i, const auto& P_j) {
    result.errors_m.push_back(RpeError(Q_i, Q_j, P_i, P_j));
  });
  return result;
}

RpeResult ComputeRpe(const PosePairs& pairs, const RpeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ComputeRpe: " + why);
  if (pairs.size() <= static_cast<size_t>(options.delta_frames)) {
    throw std::invalid_argument(
        "ComputeRpe: " + std::to_string(pairs.size()) + " poses give no pair at delta_frames " +
        std::to_string(options.delta_frames) + "; expected more than delta_frames poses");
  }
  RpeResult result;
  result.stats = ComputeStreamedErrorStatistics([&](const std::function<void(double)>& visit) {
    ForEachRpePair(pairs, options, [&](const auto& Q_i, const auto& Q_j, const auto& P_i, const auto& P_j) {
      visit(RpeError(Q_i, Q_j, P_i, P_j));
    });
  });
  return result;
}

}  // namespace wb
