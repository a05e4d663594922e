#include "slam/core/revisit_merger.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

constexpr int kNodesPerPass = 9;

// 'passes' passes over x = 0 .. 2 m (a node every 0.25 m, pass p 2 cm * p to
// the left and 10 m of travel after the one before), one chain of odometry
// edges; pass 0 driven in reverse with 'first_reversed'.
NodeGraph Passes(int passes, bool first_reversed = false) {
  NodeGraph g;
  for (int pass = 0; pass < passes; ++pass) {
    for (int k = 0; k < kNodesPerPass; ++k) {
      Node node;
      node.id = static_cast<int64_t>(g.nodes.size());
      node.travel_m = 10.0 * pass + 0.25 * k;
      node.reversing = first_reversed && pass == 0;
      g.nodes.push_back(node);
      g.graph.AddNode({0.25 * k, 0.02 * pass, 0.0});
      if (node.id == 0) continue;
      internal::PoseGraphEdge edge;
      edge.from = static_cast<int>(node.id) - 1;
      edge.to = static_cast<int>(node.id);
      edge.T_from_to = g.graph.pose(edge.from).inverse() * g.graph.pose(edge.to);
      edge.tag = node.id;
      g.graph.AddEdge(edge);
    }
  }
  return g;
}

int IdOf(int pass, int k) { return pass * kNodesPerPass + k; }

struct Decided {
  std::vector<DecidedNode> nodes;
  int64_t HostOf(int64_t id) const {
    for (const DecidedNode& d : nodes) {
      if (d.id == id) return d.host_id;
    }
    return -1;
  }
};

// Decides every node it may at 'travel_m' (far on by default).
Decided Decide(NodeGraph* g, RevisitMerger* merger, ScanBuilder* scans, double travel_m = 1000.0,
               int64_t last_anchor_id = 1000) {
  Decided decided;
  merger->DecideOldNodes(travel_m, last_anchor_id, Eigen::Matrix3d::Identity() * 1e-4,
                         [&](const Node&, const DecidedNode& d) { decided.nodes.push_back(d); }, g, scans);
  return decided;
}

TEST(RevisitMerger, MergesANodeOnMappedGroundIntoTheNearestNodeOfTheEarlierPass) {
  NodeGraph g = Passes(2);
  RevisitMerger merger(RevisitMergeOptions{}, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  const Decided decided = Decide(&g, &merger, &scans);
  EXPECT_EQ(merger.merged(), kNodesPerPass - 1);  // all but the latest node of the second pass
  EXPECT_EQ(g.decided_live, static_cast<size_t>(kNodesPerPass));
  EXPECT_EQ(g.nodes.size(), static_cast<size_t>(kNodesPerPass + 1));
  EXPECT_EQ(g.graph.size(), kNodesPerPass + 1);
  ASSERT_EQ(decided.nodes.size(), static_cast<size_t>(2 * kNodesPerPass - 1));
  EXPECT_EQ(decided.HostOf(IdOf(0, 3)), IdOf(0, 3));  // the first pass is the map
  EXPECT_EQ(decided.HostOf(IdOf(1, 3)), IdOf(0, 3));
  EXPECT_NEAR(decided.nodes.back().T_host_node.y_m, 0.02, 1e-9);
}

TEST(RevisitMerger, KeepsEveryNodeWithoutMergingRevisits) {
  NodeGraph g = Passes(2);
  RevisitMergeOptions full;
  full.merge_revisits = false;
  RevisitMerger merger(full, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  Decide(&g, &merger, &scans);
  EXPECT_EQ(merger.merged(), 0);
  EXPECT_EQ(g.decided_live, static_cast<size_t>(2 * kNodesPerPass - 1));
  EXPECT_EQ(g.graph.size(), 2 * kNodesPerPass);
}

TEST(RevisitMerger, MergesANodeOnlyOnceALoopClosureHasPlacedIt) {
  NodeGraph g = Passes(2);
  RevisitMerger merger(RevisitMergeOptions{}, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  Decide(&g, &merger, &scans, 1000.0, /*last_anchor_id=*/IdOf(1, 3));
  EXPECT_EQ(merger.merged(), 4);
}

TEST(RevisitMerger, LeavesTheNodesWithinTheLagLive) {
  NodeGraph g = Passes(2);
  RevisitMerger merger(RevisitMergeOptions{}, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  Decide(&g, &merger, &scans, /*travel_m=*/10.5 + 4.0);
  EXPECT_EQ(merger.merged(), 3);  // at 10, 10.25 and 10.5 m of travel
}

TEST(RevisitMerger, LeavesTheOpenScanLiveAndMovesItDown) {
  NodeGraph g = Passes(2);
  RevisitMerger merger(RevisitMergeOptions{}, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  scans.Touch(IdOf(1, 2), 10.5);
  Decide(&g, &merger, &scans);
  EXPECT_EQ(merger.merged(), 2);
  EXPECT_EQ(scans.open_first(), IdOf(1, 0));
}

TEST(RevisitMerger, KeepsAsManyPassesOfAPlaceAsMergeKeptPasses) {
  NodeGraph g = Passes(3);
  RevisitMergeOptions two;
  two.merge_kept_passes = 2;
  RevisitMerger merger(two, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  const Decided decided = Decide(&g, &merger, &scans);
  EXPECT_EQ(merger.merged(), kNodesPerPass - 1);
  EXPECT_EQ(decided.HostOf(IdOf(1, 3)), IdOf(1, 3));
  EXPECT_EQ(decided.HostOf(IdOf(2, 3)), IdOf(1, 3));  // the nearer of the two kept
}

TEST(RevisitMerger, DoesNotMergeIntoAPassDrivenTheOtherWay) {
  NodeGraph g = Passes(2, /*first_reversed=*/true);
  RevisitMerger merger(RevisitMergeOptions{}, LoopCandidateOptions{});
  ScanBuilder scans{ScanOptions{}};
  Decide(&g, &merger, &scans);
  EXPECT_EQ(merger.merged(), 0);
}

TEST(RevisitMergeOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(RevisitMergeOptions{}), "valid"); }

TEST(RevisitMergeOptions, RefusesANegativeLag) {
  RevisitMergeOptions o;
  o.merge_lag_m = -4.0;
  EXPECT_EQ(WhyInvalid(o), "merge_lag_m must not be negative, got -4");
}

TEST(RevisitMergeOptions, RefusesANegativeRadius) {
  RevisitMergeOptions o;
  o.merge_radius_m = -0.25;
  EXPECT_EQ(WhyInvalid(o), "merge_radius_m must not be negative, got -0.25");
}

TEST(RevisitMergeOptions, RefusesANegativeHeadingDifference) {
  RevisitMergeOptions o;
  o.merge_max_yaw_rad = -0.3;
  EXPECT_EQ(WhyInvalid(o), "merge_max_yaw_rad must not be negative, got -0.3");
}

TEST(RevisitMergeOptions, RefusesKeepingNoPass) {
  RevisitMergeOptions o;
  o.merge_kept_passes = 0;
  EXPECT_EQ(WhyInvalid(o), "merge_kept_passes must be at least 1, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
