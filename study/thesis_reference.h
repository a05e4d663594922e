#pragma once

// The thesis's published result tables (study/data/thesis_results.json, transcribed from
// [thesis: Tables 1-6, App. 2-21] with notes on its labels), embedded in the program so that every
// study report prints them beside our own figures. Keys: phase1_per_loop,
// phase1_difference, phase1_centralized_difference, phase2_difference,
// phase2_centralized_difference, table2_difference_pct,
// table3_centralized_difference_pct, table4_final_S2_5_loops,
// table5_real_robot_S2, table6_random_track, slam_rate_hz.

#include <nlohmann/json.hpp>

namespace wb {

const nlohmann::json& ThesisResults();

}  // namespace wb
