#include "slam/core/scan_builder.h"

#include <gtest/gtest.h>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

// Nodes every 0.25 m of straight travel; node k holds tips[k] tips, each at
// (0, 0.001 i, 0.1) in its frame. The last node is the open one.
std::vector<Node> Row(const std::vector<int>& tips, TipStore* store) {
  std::vector<Node> nodes(tips.size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    nodes[k].id = static_cast<int64_t>(k);
    nodes[k].travel_m = 0.25 * static_cast<double>(k);
    if (k > 0) nodes[k].T_previous_node = {0.25, 0.0, 0.0};
    std::vector<Eigen::Vector3d> node_tips;
    for (int i = 0; i < tips[k]; ++i) node_tips.emplace_back(0.0, 0.001 * i, 0.1);
    store->Store(node_tips, &nodes[k]);
  }
  return nodes;
}

ScanOptions FewPoints() {
  ScanOptions o;
  o.scan_min_points = 2;
  return o;
}

TEST(ScanBuilder, EndsAnEpisodeAfterAContactFreeGap) {
  TipStore store;
  const std::vector<Node> nodes = Row({3, 3, 0, 0}, &store);
  ScanBuilder scans(FewPoints());
  scans.Touch(0, 0.0);
  scans.Touch(1, 0.25);
  EXPECT_FALSE(scans.EndEpisode(nodes, store, 0.5, 1.0));  // 0.25 m without contact
  const std::optional<Scan> scan = scans.EndEpisode(nodes, store, 0.55, 1.0);
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->first, 0);
  EXPECT_EQ(scan->last, 2);
  EXPECT_EQ(scans.open_first(), -1);
}

TEST(ScanBuilder, CutsAnEpisodeThatGrowsTooLong) {
  TipStore store;
  const std::vector<Node> nodes = Row({3, 3, 3, 3, 3, 3, 3, 3}, &store);
  ScanBuilder scans(FewPoints());
  for (int k = 0; k < 6; ++k) scans.Touch(k, 0.25 * k);
  EXPECT_FALSE(scans.EndEpisode(nodes, store, 1.25, 1.0));
  EXPECT_TRUE(scans.EndEpisode(nodes, store, 1.5, 1.0));
}

TEST(ScanBuilder, PlacesTheTipsInTheFrameOfTheLastNodeWithTips) {
  TipStore store;
  const std::vector<Node> nodes = Row({1, 1, 0, 0}, &store);
  ScanBuilder scans(FewPoints());
  scans.Touch(0, 0.0);
  const std::optional<Scan> scan = scans.EndEpisode(nodes, store, 1.0, 1.0);
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->anchor, 1);
  ASSERT_EQ(scan->tips_anchor_m.size(), 2u);
  EXPECT_NEAR(scan->tips_anchor_m[0].x(), -0.25, 1e-12);
  EXPECT_NEAR(scan->tips_anchor_m[1].x(), 0.0, 1e-12);
}

TEST(ScanBuilder, PlacesTheNodesWithTheScaledOdometry) {
  TipStore store;
  const std::vector<Node> nodes = Row({1, 1, 0}, &store);
  ScanBuilder scans(FewPoints());
  scans.Touch(0, 0.0);
  const std::optional<Scan> scan = scans.EndEpisode(nodes, store, 1.0, 1.1);
  ASSERT_TRUE(scan);
  EXPECT_NEAR(scan->tips_anchor_m[0].x(), -0.275, 1e-12);
}

TEST(ScanBuilder, DropsAnEpisodeWithTooFewTips) {
  TipStore store;
  const std::vector<Node> nodes = Row({1, 0, 0}, &store);
  ScanBuilder scans(FewPoints());
  scans.Touch(0, 0.0);
  EXPECT_FALSE(scans.EndEpisode(nodes, store, 1.0, 1.0));
  EXPECT_EQ(scans.open_first(), -1);
}

TEST(ScanBuilder, TheOpenEpisodeMovesDownWhenAnEarlierNodeLeavesTheGraph) {
  ScanBuilder scans(FewPoints());
  scans.NodeRemoved();
  EXPECT_EQ(scans.open_first(), -1);
  scans.Touch(5, 1.0);
  scans.Touch(6, 1.25);
  scans.NodeRemoved();
  EXPECT_EQ(scans.open_first(), 4);
}

TEST(ScanOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(ScanOptions{}), "valid"); }

TEST(ScanOptions, RefusesAnEndGapThatIsNotPositive) {
  ScanOptions o;
  o.scan_end_gap_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "scan_end_gap_m must be positive, got 0");
}

TEST(ScanOptions, RefusesAMaximumLengthThatIsNotPositive) {
  ScanOptions o;
  o.scan_max_length_m = -1.5;
  EXPECT_EQ(WhyInvalid(o), "scan_max_length_m must be positive, got -1.5");
}

TEST(ScanOptions, RefusesAScanOfNoPoints) {
  ScanOptions o;
  o.scan_min_points = 0;
  EXPECT_EQ(WhyInvalid(o), "scan_min_points must be at least 1, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
