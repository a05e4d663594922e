#include "slam/internal/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace wb {
namespace internal {
namespace {

// A 4 x 2 m rectangle driven in 0.25 m steps, corners turned in one step.
std::vector<Se2> RectangleLoop() {
  std::vector<Se2> poses = {{0.0, 0.0, 0.0}};
  const double lengths_m[4] = {4.0, 2.0, 4.0, 2.0};
  for (const double length_m : lengths_m) {
    for (int i = 0; i < static_cast<int>(length_m / 0.25); ++i) poses.push_back(poses.back() * Se2{0.25, 0.0, 0.0});
    poses.back().yaw_rad = NormalizeAngle(poses.back().yaw_rad + M_PI / 2);
  }
  return poses;
}

PoseGraphEdge Edge(int from, int to, const Se2& T_from_to, double sigma_m, double sigma_rad) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.T_from_to = T_from_to;
  e.information = Eigen::Vector3d(1 / (sigma_m * sigma_m), 1 / (sigma_m * sigma_m), 1 / (sigma_rad * sigma_rad))
                      .asDiagonal();
  return e;
}

double WorstPositionError(const PoseGraph2d& graph, const std::vector<Se2>& truth) {
  double worst_m = 0.0;
  for (int i = 0; i < graph.size(); ++i) {
    worst_m = std::max(worst_m, (graph.pose(i).translation() - truth[static_cast<size_t>(i)].translation()).norm());
  }
  return worst_m;
}

// Odometry edges that over-turn every step by 'yaw_bias_rad', chained into the initial poses.
PoseGraph2d DriftedGraph(const std::vector<Se2>& truth, double yaw_bias_rad) {
  PoseGraph2d graph;
  graph.AddNode(truth[0]);
  for (size_t i = 1; i < truth.size(); ++i) {
    Se2 measured = truth[i - 1].inverse() * truth[i];
    measured.yaw_rad += yaw_bias_rad;
    graph.AddNode(graph.pose(static_cast<int>(i) - 1) * measured);
    graph.AddEdge(Edge(static_cast<int>(i) - 1, static_cast<int>(i), measured, 0.01, 0.01));
  }
  return graph;
}

TEST(PoseGraph2d, OptimisationWithOneLoopEdgeRecoversADriftedLoop) {
  const std::vector<Se2> truth = RectangleLoop();
  PoseGraph2d graph = DriftedGraph(truth, 0.004);
  const int last = graph.size() - 1;
  ASSERT_GT(WorstPositionError(graph, truth), 0.3) << "the test needs visible drift";
  // The robot is back at the start: the loop edge says where, exactly.
  graph.AddEdge(Edge(0, last, truth[0].inverse() * truth[static_cast<size_t>(last)], 0.005, 0.002));
  ASSERT_TRUE(graph.Optimise(50));
  EXPECT_LT(WorstPositionError(graph, truth), 0.06);
  EXPECT_NEAR(graph.pose(last).x_m, truth.back().x_m, 0.01);
  EXPECT_NEAR(graph.pose(last).y_m, truth.back().y_m, 0.01);
}

TEST(PoseGraph2d, TheFirstNodeStaysWhereItIs) {
  const std::vector<Se2> truth = RectangleLoop();
  PoseGraph2d graph = DriftedGraph(truth, 0.004);
  graph.AddEdge(Edge(0, graph.size() - 1, Se2{1.0, 1.0, 0.5}, 0.005, 0.002));
  ASSERT_TRUE(graph.Optimise(50));
  EXPECT_EQ(graph.pose(0).x_m, 0.0);
  EXPECT_EQ(graph.pose(0).y_m, 0.0);
  EXPECT_EQ(graph.pose(0).yaw_rad, 0.0);
}

TEST(PoseGraph2d, AHuberLossKeepsAWrongLoopEdgeFromBendingTheTrajectory) {
  const std::vector<Se2> truth = RectangleLoop();
  PoseGraph2d graph;
  graph.AddNode(truth[0]);
  for (size_t i = 1; i < truth.size(); ++i) {
    graph.AddNode(truth[i]);
    graph.AddEdge(Edge(static_cast<int>(i) - 1, static_cast<int>(i), truth[i - 1].inverse() * truth[i], 0.01, 0.005));
  }
  PoseGraphEdge wrong = Edge(0, graph.size() / 2, Se2{0.0, 0.0, 0.0}, 0.02, 0.01);  // "the far corner is the start"
  wrong.huber_scale = 1.0;
  graph.AddEdge(wrong);
  ASSERT_TRUE(graph.Optimise(50));
  EXPECT_LT(WorstPositionError(graph, truth), 0.5);
}

TEST(PoseGraph2d, AnEdgeToAMissingNodeIsRefused) {
  PoseGraph2d graph;
  graph.AddNode({});
  EXPECT_THROW(graph.AddEdge(Edge(0, 1, {}, 1.0, 1.0)), std::invalid_argument);
}

// Nodes 0 -> 1 -> 2 on a line, 1 m apart; node 3 stands 0.1 m left of node 1
// (a later pass over the same ground), joined to node 2 by odometry.
PoseGraph2d RevisitedLine() {
  PoseGraph2d graph;
  for (const Se2& pose : {Se2{0, 0, 0}, Se2{1, 0, 0}, Se2{2, 0, 0}, Se2{1, 0.1, 0}}) graph.AddNode(pose);
  graph.AddEdge(Edge(0, 1, {1, 0, 0}, 0.01, 0.01));
  graph.AddEdge(Edge(1, 2, {1, 0, 0}, 0.01, 0.01));
  graph.AddEdge(Edge(2, 3, graph.pose(2).inverse() * graph.pose(3), 0.01, 0.01));
  return graph;
}

TEST(PoseGraph2d, AMergedNodesEdgesMoveOntoTheNodeItMergesInto) {
  PoseGraph2d graph = RevisitedLine();
  graph.MergeNode(3, 1);
  ASSERT_EQ(graph.size(), 3);
  ASSERT_EQ(graph.edges().size(), 3u);
  const PoseGraphEdge& moved = graph.edges()[2];
  EXPECT_EQ(moved.from, 2);
  EXPECT_EQ(moved.to, 1);
  EXPECT_EQ(moved.tag, -1);
  // Through the offset: node 1 as node 2 saw node 3, shifted by 0.1 m back.
  EXPECT_NEAR(moved.T_from_to.x_m, -1.0, 1e-12);
  EXPECT_NEAR(moved.T_from_to.y_m, 0.0, 1e-12);
}

TEST(PoseGraph2d, AMergedEdgesInformationCarriesItsHeadingErrorIntoPositionAtTheLeverArm) {
  // Edge 2 -> 3 (sigma 0.01 m, 0.01 rad) moves onto node 1, 0.1 m right of
  // node 3: a heading error of the edge swings node 1 by 0.1 m per radian.
  PoseGraph2d graph = RevisitedLine();
  graph.MergeNode(3, 1);
  const Eigen::Matrix3d covariance = graph.edges()[2].information.inverse();
  // Node 1 seen from node 2 is at (-1, 0); the lever arm from 3 to 1 is (0, -0.1) in node 2's frame.
  EXPECT_NEAR(covariance(0, 0), 1e-4 + 0.1 * 0.1 * 1e-4, 1e-12);
  EXPECT_NEAR(covariance(1, 1), 1e-4, 1e-12);
  EXPECT_NEAR(covariance(0, 2), 0.1 * 1e-4, 1e-12);
  EXPECT_NEAR(covariance(2, 2), 1e-4, 1e-12);
}

TEST(PoseGraph2d, AnEdgeLeavingAMergedNodeIsTurnedIntoTheFrameOfTheNodeItMergesInto) {
  PoseGraph2d graph;
  graph.AddNode({0, 0, 0});
  graph.AddNode({0, 0, M_PI / 2});  // the same place, facing left
  graph.AddNode({1, 0, 0});
  PoseGraphEdge odometry = Edge(0, 2, {1, 0, 0}, 1.0, 1.0);
  odometry.tag = 1;  // not fused with the moved edge
  graph.AddEdge(odometry);
  PoseGraphEdge along = Edge(1, 2, graph.pose(1).inverse() * graph.pose(2), 0.01, 0.01);
  along.information(1, 1) = 1e6;  // sharp across node 1's heading: node 0's x
  graph.AddEdge(along);
  graph.MergeNode(1, 0);
  ASSERT_EQ(graph.edges().size(), 2u);
  const PoseGraphEdge& moved = graph.edges()[1];
  EXPECT_EQ(moved.from, 0);
  EXPECT_EQ(moved.to, 1);
  EXPECT_NEAR(moved.information(0, 0), 1e6, 1e-3);
  EXPECT_NEAR(moved.information(1, 1), 1e4, 1e-3);
}

TEST(PoseGraph2d, RepeatedPassesFuseIntoOneEdgeWeightedByTheirInformation) {
  // Two revisits of node 1 each say node 2 is 1 m, then 1.2 m ahead of it.
  PoseGraph2d graph;
  for (const Se2& pose : {Se2{0, 0, 0}, Se2{1, 0, 0}, Se2{2, 0, 0}, Se2{1, 0, 0}, Se2{1, 0, 0}}) graph.AddNode(pose);
  graph.AddEdge(Edge(0, 1, {1, 0, 0}, 0.01, 0.01));
  PoseGraphEdge tagged = Edge(1, 2, {1, 0, 0}, 0.01, 0.01);
  tagged.tag = 7;
  graph.AddEdge(tagged);
  graph.AddEdge(Edge(3, 2, {1.0, 0, 0}, 0.02, 0.01));   // information 2500
  graph.AddEdge(Edge(4, 2, {1.2, 0, 0}, 0.01, 0.01));   // information 10000
  graph.AddEdge(Edge(3, 4, {0, 0, 0}, 0.01, 0.01));     // joins the two revisits: dropped once both are node 1
  graph.MergeNode(4, 1);
  graph.MergeNode(3, 1);
  ASSERT_EQ(graph.size(), 3);
  ASSERT_EQ(graph.edges().size(), 3u) << "the tagged odometry edge 1 -> 2 stays apart, the revisits fuse";
  EXPECT_EQ(graph.edges()[1].tag, 7);
  EXPECT_EQ(graph.edges()[1].T_from_to.x_m, 1.0);
  const PoseGraphEdge& fused = graph.edges()[2];
  EXPECT_EQ(fused.from, 1);
  EXPECT_EQ(fused.to, 2);
  EXPECT_NEAR(fused.T_from_to.x_m, (2500 * 1.0 + 10000 * 1.2) / 12500, 1e-12);
  EXPECT_NEAR(fused.information(0, 0), 12500, 1e-6);
}

TEST(PoseGraph2d, RemovingAChainNodeJoinsItsNeighboursByTheComposedMeasurements) {
  // 0 -> 1 -> 2: 1 m ahead, then a quarter turn and 1 m ahead; the poses
  // disagree with the measurements on purpose: they must not be used.
  PoseGraph2d graph;
  for (const Se2& pose : {Se2{0, 0, 0}, Se2{5, 5, 1}, Se2{-3, 2, 0}}) graph.AddNode(pose);
  graph.AddEdge(Edge(0, 1, {1, 0, M_PI / 2}, 0.01, 0.1));
  graph.AddEdge(Edge(1, 2, {1, 0, 0}, 0.02, 0.01));
  ASSERT_TRUE(graph.RemoveChainNode(1));
  ASSERT_EQ(graph.size(), 2);
  ASSERT_EQ(graph.edges().size(), 1u);
  const PoseGraphEdge& joined = graph.edges()[0];
  EXPECT_EQ(joined.from, 0);
  EXPECT_EQ(joined.to, 1);
  EXPECT_NEAR(joined.T_from_to.x_m, 1.0, 1e-12);
  EXPECT_NEAR(joined.T_from_to.y_m, 1.0, 1e-12);
  EXPECT_NEAR(joined.T_from_to.yaw_rad, M_PI / 2, 1e-12);
  const Eigen::Matrix3d covariance = joined.information.inverse();
  // x: the first edge's 0.01 m, the second's 0.02 m across (turned a quarter),
  // and the first's 0.1 rad swinging the second's 1 m (along -x).
  EXPECT_NEAR(covariance(0, 0), 1e-4 + 4e-4 + 1e-2, 1e-10);
  EXPECT_NEAR(covariance(1, 1), 1e-4 + 4e-4, 1e-10);
  EXPECT_NEAR(covariance(2, 2), 1e-2 + 1e-4, 1e-10);
}

TEST(PoseGraph2d, ANodeWithALoopEdgeIsNoChainLinkToRemove) {
  PoseGraph2d graph = RevisitedLine();
  PoseGraphEdge loop = Edge(0, 1, {1, 0, 0}, 0.02, 0.01);
  loop.huber_scale = 2.0;
  graph.AddEdge(loop);
  EXPECT_FALSE(graph.RemoveChainNode(1));
  EXPECT_EQ(graph.size(), 4);
  EXPECT_TRUE(graph.RemoveChainNode(2));
}

TEST(PoseGraph2d, NodeZeroCannotBeMerged) {
  PoseGraph2d graph = RevisitedLine();
  EXPECT_THROW(graph.MergeNode(0, 1), std::invalid_argument);
  EXPECT_THROW(graph.MergeNode(2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace internal
}  // namespace wb
