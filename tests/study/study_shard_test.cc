// Shards of a study (study/study_shard.h): what --shard K/N accepts, and that
// the shards cover every cell once.

#include "study/study_shard.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/common/broken_rule.h"

#include "study/study_options.h"
#include "study/study_plan.h"

namespace wb {
namespace {

std::string Refusal(const std::string& text) {
  return InvalidArgumentOf([&] { ParseStudyShard(text); });
}

TEST(StudyShard, IsWrittenKOfN) {
  const StudyShard shard = ParseStudyShard("3/4");
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 4);
  EXPECT_EQ(ShardManifestPath(shard), "shards/shard-3-of-4.json");
}

TEST(StudyShard, AnythingElseIsRefusedWithWhatIsExpected) {
  for (const char* bad : {"5/4", "0/4", "2", "2/", "a/4", "2/4x", "1/0"}) {
    EXPECT_EQ(Refusal(bad), std::string("shard '") + bad + "': expected K/N with 1 <= K <= N, e.g. 2/4") << bad;
  }
}

TEST(StudyShard, TheShardsCoverEveryCellOnceInBlocksThatDifferByOneAtMost) {
  for (size_t cells : {0u, 1u, 7u, 192u}) {
    for (int n = 1; n <= 9; ++n) {
      size_t next = 0;
      for (int k = 1; k <= n; ++k) {
        const auto [first, last] = ShardCellRange(cells, {k, n});
        EXPECT_EQ(first, next);
        EXPECT_LE(last - first, cells / static_cast<size_t>(n) + 1);
        EXPECT_GE(last - first, cells / static_cast<size_t>(n));
        next = last;
      }
      EXPECT_EQ(next, cells);
    }
  }
}

TEST(StudyShard, TheLabArenaIsInThePlanInputsAndTheThesisArenaIsNot) {
  StudyOptions options;
  options.tracks = {"line"};
  options.arena = "lab";
  const nlohmann::json inputs = StudyPlanInputs(options, PlanStudy(options));
  EXPECT_EQ(inputs.at("arena"), "lab");
  EXPECT_EQ(StudyOptionsOfPlanInputs(inputs, "elsewhere").arena, "lab");
  options.arena = "thesis";
  const nlohmann::json thesis = StudyPlanInputs(options, PlanStudy(options));
  EXPECT_FALSE(thesis.contains("arena"));
  EXPECT_EQ(StudyOptionsOfPlanInputs(thesis, "elsewhere").arena, "thesis");
}

TEST(StudyShard, ThePlanInputsPlanTheSameStudyAgain) {
  StudyOptions options;
  options.phase = StudyPhase::kPhase2;
  options.tracks = {"line", "eight"};
  options.seeds = {100, 105};
  options.replay.map_voxel_size_m = 0.02;
  options.estimators = {"odometry", "core"};
  options.replay.estimator_parameters = {{"heading_drift_min_span_s", 30}};
  const StudyPlan plan = PlanStudy(options);
  const StudyOptions again = StudyOptionsOfPlanInputs(StudyPlanInputs(options, plan), "elsewhere");
  const StudyPlan replanned = PlanStudy(again);
  EXPECT_EQ(replanned.configurations, plan.configurations);
  EXPECT_EQ(replanned.seeds, plan.seeds);
  EXPECT_EQ(replanned.tracks, plan.tracks);
  EXPECT_EQ(replanned.loops, plan.loops);
  EXPECT_EQ(StudyCells(replanned).size(), StudyCells(plan).size());
  EXPECT_EQ(again.replay.map_voxel_size_m, 0.02);
  EXPECT_EQ(again.replay.estimator_parameters, options.replay.estimator_parameters);
  EXPECT_EQ(again.output_dir, "elsewhere");
}

}  // namespace
}  // namespace wb
