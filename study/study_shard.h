#pragma once

// A study split into N shards that run anywhere (GNU parallel, a Slurm job
// array) and are merged into the study an unsharded run writes
// (study_merge.h). Shard K of N runs a contiguous block of the study's cells
// in StudyCells order, so it depends only on K, N and the plan, and a shard
// needs few recordings beyond its own.

#include <cstddef>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace wb {

struct StudyOptions;
struct StudyPlan;

struct StudyShard {
  int index = 1;  // K, from 1
  int count = 1;  // N; 1 is the whole study

  bool whole() const { return count == 1; }
  bool IsValid(std::string* why) const;
};

// "K/N" with 1 <= K <= N; throws std::invalid_argument naming what is expected.
StudyShard ParseStudyShard(const std::string& text);

// The cells [first, last) of shard K of N among `cells`: sizes differ by one at most.
std::pair<size_t, size_t> ShardCellRange(size_t cells, const StudyShard& shard);

// "shards/shard-K-of-N.json", relative to the phase's folder.
std::string ShardManifestPath(const StudyShard& shard);

// What merge needs to plan the same study again: the options that shape the
// grid, with the configurations as resolved (a phase-2 or final plan reads
// them from an earlier phase, which the merging machine may not have).
nlohmann::json StudyPlanInputs(const StudyOptions& options, const StudyPlan& plan);
// The options of those inputs; `output_dir` as given. Throws
// std::invalid_argument for inputs that are not such an object.
StudyOptions StudyOptionsOfPlanInputs(const nlohmann::json& inputs, const std::string& output_dir);

}  // namespace wb
