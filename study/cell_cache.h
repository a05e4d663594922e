#pragma once

// A cell's replay as its run folder keeps it: cell.json (what made it) is
// written after every other output, so a folder with a cell.json of the same
// key holds a complete result that a later study, or a merge of shards, reuses.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "replay/replay_options.h"
#include "study/study_options.h"
#include "study/study_plan.h"

namespace wb {

// The study's replay options with one fault case's injected faults: what the
// sensor front end of that case's cells runs with.
ReplayOptions FaultCaseReplayOptions(const StudyOptions& options, const StudyPlan& plan, size_t fault_case);

// The replay options of one cell: its fault case's, with the cell's
// configuration and estimator.
ReplayOptions CellReplayOptions(const StudyOptions& options, const StudyPlan& plan, const StudyCell& cell);

// What makes a replay's result reusable: the same recording, replay options
// and build of the program (any rebuild replays again).
nlohmann::json CellKey(const ReplayOptions& replay, const std::string& dataset_sha256);

// The result.json content of a completed replay in run_dir with this key.
std::optional<nlohmann::json> CachedResult(const std::string& run_dir, const nlohmann::json& key);

}  // namespace wb
