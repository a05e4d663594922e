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

}  // namespace
}  // namespace internal
}  // namespace wb
