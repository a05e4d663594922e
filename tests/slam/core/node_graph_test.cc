#include "slam/core/node_graph.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace wb {
namespace core {
namespace {

// Nodes with ids 0, 2 and 5 (the others merged away), each 1 m on along x in
// the odometry and placed 0.1 m to the left of it in the graph.
NodeGraph ThreeNodes() {
  NodeGraph g;
  for (const int64_t id : {0, 2, 5}) {
    Node node;
    node.id = id;
    node.T_odom_node = {static_cast<double>(g.nodes.size()), 0.0, 0.0};
    node.T_previous_node = {1.0, 0.0, 0.0};
    g.nodes.push_back(node);
    g.graph.AddNode({node.T_odom_node.x_m, 0.1, 0.0});
  }
  return g;
}

TEST(NodeGraph, FindsANodeByItsIdAndSaysWhenItIsGone) {
  const NodeGraph g = ThreeNodes();
  EXPECT_EQ(g.IndexOf(5), 2);
  try {
    g.IndexOf(3);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), "core: node 3 is gone");
  }
}

TEST(NodeGraph, TheCorrectionTakesANodesOdometryPoseToItsGraphPose) {
  const NodeGraph g = ThreeNodes();
  const Se2 T_world_node = g.Correction(1) * g.nodes[1].T_odom_node;
  EXPECT_NEAR(T_world_node.x_m, 1.0, 1e-12);
  EXPECT_NEAR(T_world_node.y_m, 0.1, 1e-12);
}

TEST(NodeGraph, ADecidedNodeSitsAtItsHostsPoseAndOffset) {
  const NodeGraph g = ThreeNodes();
  const Se2 T_world_node = g.DecidedPose(g.graph, 2, {0.0, 0.05, 0.0});
  EXPECT_NEAR(T_world_node.x_m, 1.0, 1e-12);
  EXPECT_NEAR(T_world_node.y_m, 0.15, 1e-12);
}

TEST(NodeGraph, RescalingSetsTheTaggedOdometryEdgesOnly) {
  NodeGraph g = ThreeNodes();
  internal::PoseGraphEdge made;
  made.from = 0;
  made.to = 1;
  made.tag = 2;  // node 2's odometry edge
  g.graph.AddEdge(made);
  internal::PoseGraphEdge merged = made;
  merged.tag = -1;
  g.graph.AddEdge(merged);
  g.RescaleOdometryEdges(1.1, &g.graph);
  EXPECT_NEAR(g.graph.edges()[0].T_from_to.x_m, 1.1, 1e-12);
  EXPECT_EQ(g.graph.edges()[1].T_from_to.x_m, 0.0);
}

TEST(OdometryMotion, ScalesTheTranslationAndAddsTheExpectedHeadingDrift) {
  Node node;
  node.T_previous_node = {0.2, 0.01, 0.1};
  node.yaw_adjust_rad = 0.002;
  const Se2 motion = OdometryMotion(node, 1.05);
  EXPECT_NEAR(motion.x_m, 0.21, 1e-12);
  EXPECT_NEAR(motion.y_m, 0.0105, 1e-12);
  EXPECT_NEAR(motion.yaw_rad, 0.102, 1e-12);
}

}  // namespace
}  // namespace core
}  // namespace wb
