#include "slam/core/core_options.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/core/core_estimator.h"
#include "slam/estimator.h"
#include "tests/slam/why_invalid.h"

namespace wb {
namespace {

// "estimator_parameters" of every result.json before the options were split
// by stage (golden/data/circle_S2_3loops/metrics.json), and the order the
// parameters were listed in.
const char* const kParametersBeforeTheSplit = R"({"ambiguity_inlier_fraction": 0.85, "ambiguity_restarts": 8,
  "ambiguity_tolerance_m": 0.05, "ambiguity_tolerance_rad": 0.03, "heading_drift_estimation": true,
  "heading_drift_min_span_s": 60.0, "heading_drift_window_s": 300.0, "icp_coarse_correspondence_m": 0.4,
  "icp_fine_correspondence_m": 0.06, "icp_max_iterations": 30, "inlier_distance_m": 0.02, "keyframe_distance_m": 0.25,
  "keyframe_rotation_rad": 0.2, "loop_huber_scale": 2.0, "loop_max_candidates": 3, "loop_min_travel_gap_m": 4.0,
  "loop_older_passes_in_turn": true, "loop_search_radius_m": 1.0, "loop_sigma_m": 0.02, "loop_sigma_rad": 0.01,
  "loop_target_min_points": 40, "loop_target_window_m": 2.0, "max_correction_m": 0.6, "max_correction_rad": 0.25,
  "max_inlier_rmse_m": 0.01, "merge_kept_passes": 1, "merge_lag_m": 4.0, "merge_max_yaw_rad": 0.3,
  "merge_radius_m": 0.25, "merge_revisits": true, "min_inlier_ratio": 0.85, "node_voxel_m": 0.01,
  "odom_bias_walk_radps_per_sqrt_s": 3.88e-05, "odom_sigma_along_per_m": 0.06, "odom_sigma_floor_m": 0.001,
  "odom_sigma_floor_rad": 0.0005, "odom_sigma_lateral_per_m": 0.01, "odom_sigma_yaw_per_rad": 0.015,
  "odom_sigma_yaw_per_s": 0.00024, "optimiser_iterations": 30, "place_threshold": 0.0, "place_window_frames": 5,
  "same_direction_only": true, "scale_estimation": true, "scale_group_max_rms_m": 0.01, "scale_group_min_whiskers": 4,
  "scale_min_free_frames": 10, "scale_min_groups": 10, "scale_refresh_change": 0.002, "scan_end_gap_m": 0.3,
  "scan_max_length_m": 1.5, "scan_min_points": 40})";

const std::vector<std::string> kOrderBeforeTheSplit = {
    "keyframe_distance_m", "keyframe_rotation_rad", "node_voxel_m", "scan_end_gap_m", "scan_max_length_m",
    "scan_min_points", "loop_min_travel_gap_m", "loop_search_radius_m", "loop_target_window_m", "loop_max_candidates",
    "loop_older_passes_in_turn", "same_direction_only", "loop_target_min_points", "icp_coarse_correspondence_m",
    "icp_fine_correspondence_m", "icp_max_iterations", "inlier_distance_m", "min_inlier_ratio", "max_inlier_rmse_m",
    "max_correction_m", "max_correction_rad", "ambiguity_restarts", "ambiguity_tolerance_m",
    "ambiguity_tolerance_rad", "ambiguity_inlier_fraction", "odom_sigma_along_per_m", "odom_sigma_lateral_per_m",
    "odom_sigma_yaw_per_rad", "odom_sigma_yaw_per_s", "odom_bias_walk_radps_per_sqrt_s", "odom_sigma_floor_m",
    "odom_sigma_floor_rad", "loop_sigma_m", "loop_sigma_rad", "loop_huber_scale", "optimiser_iterations",
    "merge_revisits", "merge_lag_m", "merge_radius_m", "merge_max_yaw_rad", "merge_kept_passes", "place_threshold",
    "place_window_frames", "heading_drift_estimation", "heading_drift_window_s", "heading_drift_min_span_s",
    "scale_estimation", "scale_refresh_change", "scale_min_groups", "scale_group_min_whiskers",
    "scale_group_max_rms_m", "scale_min_free_frames"};

std::string MakeError(const nlohmann::json& overrides) {
  try {
    MakeEstimator("core", 0.01, overrides);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(CoreOptions, TheJsonOfTheDefaultsIsTheFlatListOfBeforeTheSplit) {
  EXPECT_EQ(FieldsToJson(CoreOptions{}), nlohmann::json::parse(kParametersBeforeTheSplit));
  EXPECT_EQ(MakeEstimator("core", 0.01)->Parameters(), nlohmann::json::parse(kParametersBeforeTheSplit));
}

TEST(CoreOptions, ListsEveryParameterOnceInTheOrderOfBeforeTheSplitWithADoc) {
  std::vector<std::string> names;
  for (const FieldDescription& field : ListFields(CoreOptions{})) {
    names.push_back(field.name);
    EXPECT_FALSE(field.doc.empty()) << field.name;
  }
  EXPECT_EQ(names, kOrderBeforeTheSplit);
}

TEST(CoreOptions, AnOverrideByTheFlatNameSetsTheStagesField) {
  CoreOptions o;
  ApplyJsonFields({{"scan_min_points", 12}, {"heading_drift_min_span_s", 30.0}, {"scale_min_groups", 3}},
                  "estimator 'core'", &o);
  EXPECT_EQ(o.scans.scan_min_points, 12);
  EXPECT_EQ(o.heading_drift.fit.min_span_s, 30.0);
  EXPECT_EQ(o.scale.estimator.min_groups, 3);
}

TEST(CoreOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(CoreOptions{}), "valid"); }

TEST(CoreOptions, RefusesANumberThatIsNotFinite) {
  CoreOptions o;
  o.place_gate.place_threshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WhyInvalid(o), "place_threshold must be a finite number");
}

TEST(CoreOptions, SaysWhichStagesRuleItBreaks) {
  CoreOptions o;
  o.merging.merge_kept_passes = 0;
  EXPECT_EQ(WhyInvalid(o), "merge_kept_passes must be at least 1, got 0");
  o = CoreOptions{};
  o.scale.estimator.group_min_whiskers = 1;
  EXPECT_EQ(WhyInvalid(o), "scale_group_min_whiskers must be at least 2, got 1");
}

TEST(MakeCoreEstimator, RefusesOptionsThatAreNotValidNamingTheEstimator) {
  CoreOptions o;
  o.keyframer.keyframe_distance_m = -1.0;
  try {
    MakeCoreEstimator(o, 0.01);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "estimator 'core': keyframe_distance_m must be positive, got -1");
  }
  EXPECT_EQ(MakeError({{"keyframe_distance_m", -1}}), "estimator 'core': keyframe_distance_m must be positive, got -1");
}

TEST(MakeCoreEstimator, RefusesAVoxelSizeThatIsNotPositive) {
  EXPECT_THROW(MakeCoreEstimator(CoreOptions{}, 0.0), std::invalid_argument);
}

TEST(MakeCoreEstimator, KeepsTheOverrideErrorTexts) {
  EXPECT_EQ(MakeError({{"x", 1}}), "estimator 'core' has no parameter 'x'");
  EXPECT_EQ(MakeError({{"scan_min_points", 2.5}}),
            "estimator 'core', parameter 'scan_min_points': expected an integer, got 2.5");
  EXPECT_EQ(MakeError({{"merge_revisits", 1}}),
            "estimator 'core', parameter 'merge_revisits': expected true or false, got 1");
  EXPECT_EQ(MakeError({{"merge_lag_m", "4"}}),
            "estimator 'core', parameter 'merge_lag_m': expected a number, got \"4\"");
}

}  // namespace
}  // namespace wb
