#include "replay/run_scoring.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace wb {
namespace {

// numpy.percentile(values, percent) with its default linear interpolation.
double Percentile(std::vector<double> values, double percent) {
  std::sort(values.begin(), values.end());
  const double rank = percent / 100.0 * static_cast<double>(values.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (rank - static_cast<double>(below)) * (values[above] - values[below]);
}

ClosureErrorDistribution DistributionOf(const std::vector<LoopClosureScore>& closures) {
  ClosureErrorDistribution d;
  if (closures.empty()) return d;
  std::vector<double> m, deg;
  for (const LoopClosureScore& c : closures) {
    m.push_back(c.error_m);
    deg.push_back(c.error_deg);
  }
  d.median_m = Percentile(m, 50.0);
  d.p95_m = Percentile(m, 95.0);
  d.max_m = Percentile(m, 100.0);
  d.median_deg = Percentile(deg, 50.0);
  d.p95_deg = Percentile(deg, 95.0);
  d.max_deg = Percentile(deg, 100.0);
  return d;
}

}  // namespace

LoopClosureScores ScoreLoopClosures(const std::vector<LoopClosure>& accepted, int rejected,
                                    const FrameSpool& frames) {
  std::set<int64_t> closure_stamps_ns;
  for (const LoopClosure& c : accepted) closure_stamps_ns.insert({c.from_stamp_ns, c.to_stamp_ns});
  std::map<int64_t, Eigen::Isometry3d> truth_at;  // ground truth at the closures' stamps only
  frames.ForEach([&](const FramePoses& f) {
    if (closure_stamps_ns.count(f.stamp_ns) != 0) truth_at[f.stamp_ns] = FromPoseRecord(f.ground_truth);
  });
  LoopClosureScores scores;
  scores.accepted = static_cast<int>(accepted.size());
  scores.rejected = rejected;
  scores.false_beyond_translation_m = kFalseLoopTranslation_m;
  scores.false_beyond_rotation_deg = kFalseLoopRotation_deg;
  scores.strict_beyond_translation_m = kStrictLoopTranslation_m;
  scores.strict_beyond_rotation_deg = kStrictLoopRotation_deg;
  for (const LoopClosure& c : accepted) {
    const auto from = truth_at.find(c.from_stamp_ns);
    const auto to = truth_at.find(c.to_stamp_ns);
    if (from == truth_at.end() || to == truth_at.end()) {
      throw std::logic_error("loop closure between stamps " + std::to_string(c.from_stamp_ns) + " and " +
                             std::to_string(c.to_stamp_ns) + " ns names a frame the estimator never saw");
    }
    const Eigen::Isometry3d error = (from->second.inverse() * to->second).inverse() * c.T_from_to;
    const double rotation_deg = Eigen::AngleAxisd(error.rotation()).angle() * 180.0 / M_PI;
    const bool wrong = error.translation().norm() > kFalseLoopTranslation_m || rotation_deg > kFalseLoopRotation_deg;
    scores.false_accepted += wrong;
    scores.beyond_strict += error.translation().norm() > kStrictLoopTranslation_m || rotation_deg > kStrictLoopRotation_deg;
    scores.each.push_back({c.from_stamp_ns * 1e-9, c.to_stamp_ns * 1e-9, error.translation().norm(), rotation_deg, wrong});
  }
  scores.errors = DistributionOf(scores.each);
  return scores;
}

std::vector<double> LoopEnds(const Track& track, double last_stamp_s) {
  std::vector<double> loop_ends_s;
  for (size_t k = 1; k < track.loop_start_s().size(); ++k) {
    if (track.loop_start_s()[k] < last_stamp_s) loop_ends_s.push_back(track.loop_start_s()[k]);
  }
  loop_ends_s.push_back(last_stamp_s);
  return loop_ends_s;
}

std::vector<LoopScore> ScoreLoops(const FrameSpool& frames, const std::vector<double>& loop_ends_s) {
  const SpooledPairs odometry(frames, PoseSource::kOdometry), estimate(frames, PoseSource::kEstimate);
  const std::vector<LoopErrors> odometry_per_loop = ComputeThesisErrorsPerLoop(odometry, loop_ends_s);
  const std::vector<LoopErrors> estimate_per_loop = ComputeThesisErrorsPerLoop(estimate, loop_ends_s);
  std::vector<LoopScore> loops;
  for (size_t k = 0; k < loop_ends_s.size(); ++k) {
    const LoopErrors& o = odometry_per_loop[k];
    const LoopErrors& e = estimate_per_loop[k];
    loops.push_back(
        {o, e, ImprovementOverOdometryPercent(o.up_to_loop_end.rmse_m, e.up_to_loop_end.rmse_m)});
  }
  return loops;
}

ApeScores ScoreApe(const FrameSpool& frames) {
  const SpooledPairs odometry(frames, PoseSource::kOdometry), estimate(frames, PoseSource::kEstimate);
  ApeOptions se2;
  se2.alignment = Alignment::kSe2;
  return {ComputeApe(odometry).stats, ComputeApe(estimate).stats, ComputeApe(estimate, se2).stats};
}

RpeScores ScoreRpe(const FrameSpool& frames) {
  const SpooledPairs odometry(frames, PoseSource::kOdometry), estimate(frames, PoseSource::kEstimate);
  return {ComputeRpe(odometry).stats, ComputeRpe(estimate).stats};
}

ErrorStatistics TipErrorStatistics(const RecordSpool<double>& tip_errors_m) {
  if (tip_errors_m.size() == 0) return {};
  return ComputeStreamedErrorStatistics(
      [&tip_errors_m](const std::function<void(double)>& visit) { tip_errors_m.ForEach(visit); });
}

}  // namespace wb
