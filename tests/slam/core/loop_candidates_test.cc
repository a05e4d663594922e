#include "slam/core/loop_candidates.h"

#include <gtest/gtest.h>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

// 'passes' passes over x = 0 .. 2 m (a node every 0.25 m, 10 m of travel from
// one pass to the next), then the anchor at x = 1 m on the next pass. Each
// node has one tip, 0.1 m to its left.
struct Passes {
  NodeGraph g;
  TipStore tips;
  int anchor = 0;
};

constexpr int kNodesPerPass = 9;

void AddNode(double x_m, double travel_m, bool reversing, Passes* p) {
  Node node;
  node.id = static_cast<int64_t>(p->g.nodes.size());
  node.travel_m = travel_m;
  node.reversing = reversing;
  p->tips.Store({{0.0, 0.1, 0.1}}, &node);
  p->g.nodes.push_back(node);
  p->g.graph.AddNode({x_m, 0.0, 0.0});
}

Passes MakePasses(int passes, int reversed_pass = -1) {
  Passes p;
  for (int pass = 0; pass < passes; ++pass) {
    for (int k = 0; k < kNodesPerPass; ++k) AddNode(0.25 * k, 10.0 * pass + 0.25 * k, pass == reversed_pass, &p);
  }
  p.anchor = static_cast<int>(p.g.nodes.size());
  AddNode(1.0, 10.0 * passes + 1.0, false, &p);
  return p;
}

// The node at x = 1 m of a pass.
int MiddleOf(int pass) { return pass * kNodesPerPass + 4; }

LoopCandidateOptions Tested(int candidates) {
  LoopCandidateOptions o;
  o.loop_max_candidates = candidates;
  return o;
}

TEST(LoopCandidates, TakesTheNearestNodeOfEachEarlierPassMostRecentFirst) {
  const Passes p = MakePasses(5);
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 0, Tested(10)),
            (std::vector<int>{MiddleOf(4), MiddleOf(3), MiddleOf(2), MiddleOf(1), MiddleOf(0)}));
}

TEST(LoopCandidates, TestsTheMostRecentPassesAndTheOlderOnesInTurn) {
  const Passes p = MakePasses(5);
  for (int turn = 0; turn < 4; ++turn) {
    const int older = MiddleOf(2 - turn % 3);
    EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, turn, Tested(3)),
              (std::vector<int>{MiddleOf(4), MiddleOf(3), older}))
        << "turn " << turn;
  }
}

TEST(LoopCandidates, WithoutOlderPassesInTurnTestsTheMostRecentOnly) {
  const Passes p = MakePasses(5);
  LoopCandidateOptions o = Tested(3);
  o.loop_older_passes_in_turn = false;
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 1, o),
            (std::vector<int>{MiddleOf(4), MiddleOf(3), MiddleOf(2)}));
}

TEST(LoopCandidates, LeavesOutAPassDrivenTheOtherWay) {
  const Passes p = MakePasses(3, /*reversed_pass=*/1);
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 0, Tested(10)), (std::vector<int>{MiddleOf(2), MiddleOf(0)}));
  LoopCandidateOptions both_ways = Tested(10);
  both_ways.same_direction_only = false;
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 0, both_ways).size(), 3u);
}

TEST(LoopCandidates, LeavesOutTheTravelJustBeforeTheScan) {
  const Passes p = MakePasses(2);
  LoopCandidateOptions o = Tested(10);
  o.loop_min_travel_gap_m = 11.5;  // the last pass began 11 m of travel back
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 0, o), (std::vector<int>{MiddleOf(0)}));
}

TEST(LoopCandidates, LeavesOutNodesBeyondTheSearchRadius) {
  Passes p = MakePasses(1);
  LoopCandidateOptions o = Tested(10);
  o.loop_search_radius_m = 0.2;
  p.g.graph.set_pose(MiddleOf(0), {1.15, 0.0, 0.0});
  EXPECT_EQ(LoopCandidates(p.g, p.anchor, p.anchor, 0, o), (std::vector<int>{MiddleOf(0)}));
  o.loop_search_radius_m = 0.1;
  EXPECT_TRUE(LoopCandidates(p.g, p.anchor, p.anchor, 0, o).empty());
}

TEST(LoopCandidates, TheTargetIsTheCandidatesPassWithinTheWindowInItsFrame) {
  const Passes p = MakePasses(2);
  LoopCandidateOptions o;
  o.loop_target_window_m = 0.5;
  const internal::Cloud target = TargetAround(p.g, p.tips, MiddleOf(0), p.anchor, o);
  ASSERT_EQ(target.size(), 5u);  // x = 0.5 .. 1.5 m
  EXPECT_NEAR(target.front().x(), -0.5, 1e-12);
  EXPECT_NEAR(target.back().x(), 0.5, 1e-12);
  EXPECT_NEAR(target.front().y(), 0.1, 1e-12);
}

TEST(LoopCandidates, ANewPassIsMoreTravelAwayThanAPassSpendsInTheSearchRadius) {
  const Passes p = MakePasses(2);
  EXPECT_FALSE(NewPass(p.g.nodes, 0, kNodesPerPass - 1, LoopCandidateOptions{}));  // 2 m of travel
  EXPECT_TRUE(NewPass(p.g.nodes, kNodesPerPass - 1, kNodesPerPass, LoopCandidateOptions{}));
}

TEST(LoopCandidateOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(LoopCandidateOptions{}), "valid"); }

TEST(LoopCandidateOptions, RefusesANegativeTravelGap) {
  LoopCandidateOptions o;
  o.loop_min_travel_gap_m = -1.0;
  EXPECT_EQ(WhyInvalid(o), "loop_min_travel_gap_m must not be negative, got -1");
}

TEST(LoopCandidateOptions, RefusesASearchRadiusThatIsNotPositive) {
  LoopCandidateOptions o;
  o.loop_search_radius_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "loop_search_radius_m must be positive, got 0");
}

TEST(LoopCandidateOptions, RefusesATargetWindowThatIsNotPositive) {
  LoopCandidateOptions o;
  o.loop_target_window_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "loop_target_window_m must be positive, got 0");
}

TEST(LoopCandidateOptions, RefusesANegativeNumberOfCandidates) {
  LoopCandidateOptions o;
  o.loop_max_candidates = -1;
  EXPECT_EQ(WhyInvalid(o), "loop_max_candidates must be at least 0, got -1");
}

TEST(LoopCandidateOptions, RefusesATargetOfNoPoints) {
  LoopCandidateOptions o;
  o.loop_target_min_points = 0;
  EXPECT_EQ(WhyInvalid(o), "loop_target_min_points must be at least 1, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
