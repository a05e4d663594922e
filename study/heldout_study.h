#pragma once

// The held-out test (`study --phase heldout`, docs/study.md): phase 1 and the
// final test on test seeds, with every parameter as committed before the
// run, summarised in one file. The docs' headline figures come from it.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_options.h"
#include "study/study_plan.h"
#include "study/study_result.h"

namespace wb {

// Ten seeds from the first test seed: 100-109.
inline constexpr int kHeldoutSeeds = 10;
// The random track's layout of the held-out final test: not the development layout (0).
inline constexpr uint64_t kHeldoutTrackSeed = 101;
// The final test's configuration: the thesis's final choice (Table 4), fixed before the run.
inline constexpr char kHeldoutFinalConfiguration[] = "S2";

// The held-out protocol's studies, phase 1 then the final test, from the
// command's options: the seeds (default kHeldoutSeeds from `seed`), tracks,
// configurations of phase 1, estimators and replay options are shared; the
// final test runs kHeldoutFinalConfiguration on `track_seed`'s random track.
// Throws std::invalid_argument naming the rule for a development or other
// non-test seed, the development layout (track_seed 0), a shard (run the
// phases with --shard and merge them) or a regression gate.
std::vector<StudyOptions> HeldoutStudies(const StudyOptions& given);

// One finished study of the protocol.
struct HeldoutStage {
  StudyPlan plan;
  StudyResult result;
};

// <output_dir>/heldout/summary.json and summary.md: per stage, track and
// estimator the mean difference to odometry over the seeds with its 95 %
// interval, the worst seed, the (cell, seed) pairs better than odometry and
// the loop closures (accepted, false, beyond 5 cm or 1 deg); the seeds, the
// random track's layout and the estimator parameter overrides.
nlohmann::json HeldoutSummaryJson(const StudyOptions& given, const std::vector<HeldoutStage>& stages);
std::string HeldoutSummaryMarkdown(const StudyOptions& given, const std::vector<HeldoutStage>& stages);
void WriteHeldoutSummary(const StudyOptions& given, const std::vector<HeldoutStage>& stages);

}  // namespace wb
