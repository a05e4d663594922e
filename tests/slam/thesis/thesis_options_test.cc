#include "slam/thesis/thesis_estimator.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace {

// "estimator_parameters" of a thesis result.json before its options had a Visit.
const char* const kParametersBefore = R"({"accumulate_scans": true, "distance_loop_closure_m": 0.5,
  "gicp_corr_dist_threshold_m": 5.0, "gicp_k_correspondences": 20, "gicp_max_iterations": 200,
  "loop_gicp_corr_dist_m": 30.0, "loop_gicp_max_iterations": 100, "num_adjacent_pose_constraints": 5,
  "num_targeted_cloud": 20, "optimiser_iterations": 10, "range_of_searching_loop_closure_m": 5.0,
  "search_submap_num": 2, "threshold_loop_closure_score_m2": 0.7, "trans_for_mapupdate_m": 1.5, "use_odom": true,
  "vg_size_for_input_m": 0.0, "vg_size_for_map_m": 0.1, "voxel_leaf_size_m": 0.1})";

TEST(ThesisOptions, TheJsonOfTheDefaultsIsAsBefore) {
  EXPECT_EQ(FieldsToJson(ThesisOptions{}), nlohmann::json::parse(kParametersBefore));
  EXPECT_EQ(MakeEstimator("thesis", 0.01)->Parameters(), nlohmann::json::parse(kParametersBefore));
}

TEST(ThesisOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(ThesisOptions{}), "valid"); }

TEST(ThesisOptions, RefusesANumberThatIsNotFinite) {
  ThesisOptions o;
  o.voxel_leaf_size_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(WhyInvalid(o), "voxel_leaf_size_m must be a finite number");
}

TEST(ThesisOptions, RefusesASubmapDistanceThatIsNotPositive) {
  ThesisOptions o;
  o.trans_for_mapupdate_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "trans_for_mapupdate_m must be positive, got 0");
}

TEST(ThesisOptions, RefusesANegativeInputVoxel) {
  ThesisOptions o;
  o.vg_size_for_input_m = -0.5;
  EXPECT_EQ(WhyInvalid(o), "vg_size_for_input_m must not be negative, got -0.5");
}

TEST(ThesisOptions, RefusesANegativeMapVoxel) {
  ThesisOptions o;
  o.vg_size_for_map_m = -0.1;
  EXPECT_EQ(WhyInvalid(o), "vg_size_for_map_m must not be negative, got -0.1");
}

TEST(ThesisOptions, RefusesAFrontEndTargetOfNoSubmaps) {
  ThesisOptions o;
  o.num_targeted_cloud = 0;
  EXPECT_EQ(WhyInvalid(o), "num_targeted_cloud must be at least 1, got 0");
}

TEST(ThesisOptions, RefusesAFrontEndCorrespondenceDistanceThatIsNotPositive) {
  ThesisOptions o;
  o.gicp_corr_dist_threshold_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "gicp_corr_dist_threshold_m must be positive, got 0");
}

TEST(ThesisOptions, RefusesNoNeighboursPerCovariance) {
  ThesisOptions o;
  o.gicp_k_correspondences = 0;
  EXPECT_EQ(WhyInvalid(o), "gicp_k_correspondences must be at least 1, got 0");
}

TEST(ThesisOptions, RefusesNoFrontEndIterations) {
  ThesisOptions o;
  o.gicp_max_iterations = 0;
  EXPECT_EQ(WhyInvalid(o), "gicp_max_iterations must be at least 1, got 0");
}

TEST(ThesisOptions, RefusesANegativeLoopTargetVoxel) {
  ThesisOptions o;
  o.voxel_leaf_size_m = -0.1;
  EXPECT_EQ(WhyInvalid(o), "voxel_leaf_size_m must not be negative, got -0.1");
}

TEST(ThesisOptions, RefusesANegativeScoreThreshold) {
  ThesisOptions o;
  o.threshold_loop_closure_score_m2 = -0.7;
  EXPECT_EQ(WhyInvalid(o), "threshold_loop_closure_score_m2 must not be negative, got -0.7");
}

TEST(ThesisOptions, RefusesANegativeTravelBack) {
  ThesisOptions o;
  o.distance_loop_closure_m = -0.5;
  EXPECT_EQ(WhyInvalid(o), "distance_loop_closure_m must not be negative, got -0.5");
}

TEST(ThesisOptions, RefusesASearchRangeThatIsNotPositive) {
  ThesisOptions o;
  o.range_of_searching_loop_closure_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "range_of_searching_loop_closure_m must be positive, got 0");
}

TEST(ThesisOptions, RefusesANegativeNumberOfTargetSubmaps) {
  ThesisOptions o;
  o.search_submap_num = -1;
  EXPECT_EQ(WhyInvalid(o), "search_submap_num must be at least 0, got -1");
}

TEST(ThesisOptions, RefusesNoAdjacentEdges) {
  ThesisOptions o;
  o.num_adjacent_pose_constraints = 0;
  EXPECT_EQ(WhyInvalid(o), "num_adjacent_pose_constraints must be at least 1, got 0");
}

TEST(ThesisOptions, RefusesALoopCorrespondenceDistanceThatIsNotPositive) {
  ThesisOptions o;
  o.loop_gicp_corr_dist_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "loop_gicp_corr_dist_m must be positive, got 0");
}

TEST(ThesisOptions, RefusesNoLoopIterations) {
  ThesisOptions o;
  o.loop_gicp_max_iterations = 0;
  EXPECT_EQ(WhyInvalid(o), "loop_gicp_max_iterations must be at least 1, got 0");
}

TEST(ThesisOptions, RefusesANegativeNumberOfOptimiserIterations) {
  ThesisOptions o;
  o.optimiser_iterations = -1;
  EXPECT_EQ(WhyInvalid(o), "optimiser_iterations must be at least 0, got -1");
}

TEST(MakeThesisEstimator, RefusesOptionsThatAreNotValidNamingTheEstimator) {
  ThesisOptions o;
  o.gicp_max_iterations = 0;
  try {
    MakeThesisEstimator(o, 0.01);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "estimator 'thesis': gicp_max_iterations must be at least 1, got 0");
  }
  EXPECT_THROW(MakeEstimator("thesis", 0.01, {{"num_targeted_cloud", 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace wb
