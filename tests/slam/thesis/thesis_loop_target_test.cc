#include "slam/thesis/thesis_loop_target.h"

#include <gtest/gtest.h>

#include <vector>

namespace wb {
namespace {

constexpr double kTravelM = 0.5;  // the thesis's distance_loop_closure
constexpr double kRangeM = 5.0;   // the thesis's range_of_searching_loop_closure
constexpr int kEitherSide = 2;    // lidarslam.yaml's search_submap_num

// Submaps every 1.5 m along x, each having travelled 1.5 m more.
std::vector<ThesisSubmapPlace> StraightRun(int count) {
  std::vector<ThesisSubmapPlace> submaps;
  for (int k = 0; k < count; ++k) submaps.push_back({Eigen::Vector3d(1.5 * k, 0.0, 0.0), 1.5 * k});
  return submaps;
}

TEST(ThesisLoopTarget, MayIncludeTheNewestSubmapInItsTargetWindow) {
  // The previous submap is the nearest candidate; its window reaches the newest.
  const ThesisLoopTarget t = FindThesisLoopTarget(StraightRun(5), kTravelM, kRangeM, kEitherSide);
  EXPECT_EQ(t.candidate, 3);
  EXPECT_EQ(t.first_target, 1);
  EXPECT_EQ(t.last_target, 4);
}

TEST(ThesisLoopTarget, TakesTheNearestSubmapTheNewestTravelledFarEnoughFrom) {
  // Back at the start after a lap: submap 0 is nearer than the previous one.
  std::vector<ThesisSubmapPlace> submaps = StraightRun(8);
  submaps.push_back({Eigen::Vector3d(0.3, 0.0, 0.0), 20.0});
  const ThesisLoopTarget t = FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide);
  EXPECT_EQ(t.candidate, 0);
  EXPECT_EQ(t.first_target, 0);
  EXPECT_EQ(t.last_target, 2);
}

TEST(ThesisLoopTarget, NeedsMoreThanTheTravelDistance) {
  std::vector<ThesisSubmapPlace> submaps = {{Eigen::Vector3d(0.0, 0.0, 0.0), 0.0},
                                            {Eigen::Vector3d(0.5, 0.0, 0.0), 0.5}};
  EXPECT_EQ(FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide).candidate, -1);
  submaps.back().distance_m = 0.6;
  EXPECT_EQ(FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide).candidate, 0);
}

TEST(ThesisLoopTarget, NeedsACandidateCloserThanTheSearchRange) {
  std::vector<ThesisSubmapPlace> submaps = {{Eigen::Vector3d(0.0, 0.0, 0.0), 0.0},
                                            {Eigen::Vector3d(0.0, 5.0, 0.0), 5.0}};
  EXPECT_EQ(FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide).candidate, -1);
  submaps.back().position_world_m.y() = 4.9;
  EXPECT_EQ(FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide).candidate, 0);
}

TEST(ThesisLoopTarget, TakesTheFirstOfEquallyNearCandidates) {
  const std::vector<ThesisSubmapPlace> submaps = {{Eigen::Vector3d(-1.0, 0.0, 0.0), 0.0},
                                                  {Eigen::Vector3d(1.0, 0.0, 0.0), 2.0},
                                                  {Eigen::Vector3d(0.0, 0.0, 0.0), 4.0}};
  EXPECT_EQ(FindThesisLoopTarget(submaps, kTravelM, kRangeM, kEitherSide).candidate, 0);
}

TEST(ThesisLoopTarget, NeverMatchesTheNewestSubmapAsItsOwnCandidate) {
  EXPECT_EQ(FindThesisLoopTarget(StraightRun(1), 0.0, kRangeM, kEitherSide).candidate, -1);
  EXPECT_EQ(FindThesisLoopTarget({}, kTravelM, kRangeM, kEitherSide).candidate, -1);
}

}  // namespace
}  // namespace wb
