#include "replay/trajectory_score.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "common/option_rules.h"
#include "replay/run_result.h"

namespace wb {
namespace {

// A stamp as the shortest text that reads back to it: a loop end one ulp past
// the last stamp must not print as that stamp.
std::string Seconds(double stamp_s) {
  std::array<char, 32> text;
  const auto result = std::to_chars(text.data(), text.data() + text.size(), stamp_s);
  return std::string(text.data(), result.ptr);
}

bool LoopEndsIncrease(const std::vector<double>& ends_s, std::string* why) {
  for (size_t k = 0; k < ends_s.size(); ++k) {
    if (!std::isfinite(ends_s[k])) {
      return Require(false, "loop_ends_s[" + std::to_string(k) + "] must be finite, got " + NumberText(ends_s[k]), why);
    }
    if (k > 0 && !(ends_s[k] > ends_s[k - 1])) {
      return Require(
          false, "loop_ends_s must increase strictly, got " + Seconds(ends_s[k]) + " after " + Seconds(ends_s[k - 1]),
          why);
    }
  }
  return true;
}

// Every loop end within the ground truth that is scored, so no loop reaches
// past the data or ends before it starts.
void CheckLoopEndsWithin(const Trajectory& reference, const std::vector<double>& ends_s) {
  const double first_s = reference.front().stamp_s, last_s = reference.back().stamp_s;
  for (size_t k = 0; k < ends_s.size(); ++k) {
    if (ends_s[k] < first_s || ends_s[k] > last_s) {
      throw std::invalid_argument("ScoreTrajectories: loop_ends_s[" + std::to_string(k) + "] = " + Seconds(ends_s[k]) +
                                  " s is outside the associated ground truth, [" + Seconds(first_s) + ", " +
                                  Seconds(last_s) + "] s; expected every loop end within it");
    }
  }
}

nlohmann::json AlignmentJson(const ApeResult& ape, const ApeOptions& options) {
  const Eigen::Quaterniond q(ape.T_reference_estimate.linear());
  const Eigen::Vector3d& t = ape.T_reference_estimate.translation();
  return {{"name", ApeAlignmentName(options)},
          {"scale", ape.scale},
          {"T_reference_estimate", {{"translation_m", {t.x(), t.y(), t.z()}},
                                    {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
}

}  // namespace

bool TrajectoryScoreOptions::IsValid(std::string* why) const {
  return LoopEndsIncrease(loop_ends_s, why) && RequirePart(association, "association: ", why) &&
         RequirePart(ape, "ape: ", why) && RequirePart(rpe, "rpe: ", why);
}

TrajectoryScore ScoreTrajectories(const Trajectory& reference, const Trajectory& estimate,
                                  const TrajectoryScoreOptions& options) {
  ThrowUnlessValid("ScoreTrajectories", options);
  const AssociatedTrajectories pairs = AssociateByStamp(reference, estimate, options.association);
  CheckLoopEndsWithin(pairs.reference, options.loop_ends_s);
  TrajectoryScore score;
  score.reference_poses = reference.size();
  score.estimate_poses = estimate.size();
  score.associated_poses = pairs.reference.size();
  score.options = options;
  score.whole_run = ComputeThesisErrors(pairs.reference, pairs.estimate);
  if (!options.loop_ends_s.empty()) {
    score.per_loop = ComputeThesisErrorsPerLoop(pairs.reference, pairs.estimate, options.loop_ends_s);
  }
  score.ape = ComputeApe(pairs.reference, pairs.estimate, options.ape);
  score.rpe = ComputeRpe(pairs.reference, pairs.estimate, options.rpe);
  return score;
}

ApeOptions ParseApeAlignment(const std::string& name) {
  ApeOptions options;
  if (name == "se2") {
    options.alignment = Alignment::kSe2;
  } else if (name == "se3" || name == "sim3") {
    options.alignment = Alignment::kSe3;
  } else if (name != "none") {
    throw std::invalid_argument("unknown alignment '" + name + "': expected none, se2, se3 or sim3");
  }
  options.correct_scale = name == "sim3";
  return options;
}

std::string ApeAlignmentName(const ApeOptions& options) {
  switch (options.alignment) {
    case Alignment::kNone: return "none";
    case Alignment::kSe2: return options.correct_scale ? "sim2" : "se2";
    case Alignment::kSe3: return options.correct_scale ? "sim3" : "se3";
  }
  throw std::logic_error("unknown alignment");
}

nlohmann::json ToJson(const TrajectoryScore& score) {
  nlohmann::json per_loop = nlohmann::json::array();
  for (size_t k = 0; k < score.per_loop.size(); ++k) {
    const LoopErrors& loop = score.per_loop[k];
    per_loop.push_back({{"loop", k + 1},
                        {"end_s", loop.end_stamp_s},
                        {"up_to_loop_end", ToJson(loop.up_to_loop_end)},
                        {"loop_only", ToJson(loop.loop_only)}});
  }
  nlohmann::json ape = ToJson(score.ape.stats);
  ape["alignment"] = AlignmentJson(score.ape, score.options.ape);
  nlohmann::json rpe = ToJson(score.rpe.stats);
  rpe["delta_frames"] = score.options.rpe.delta_frames;
  rpe["all_pairs"] = score.options.rpe.all_pairs;
  return {{"poses",
           {{"ground_truth", score.reference_poses},
            {"estimate", score.estimate_poses},
            {"associated", score.associated_poses}}},
          {"association",
           {{"max_time_difference_s", score.options.association.max_time_difference_s},
            {"estimate_time_offset_s", score.options.association.estimate_time_offset_s}}},
          {"whole_run", ToJson(score.whole_run)},
          {"per_loop", per_loop},
          {"ape", ape},
          {"rpe", rpe}};
}

}  // namespace wb
