#include "slam/core/node_graph.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wb {
namespace core {

int NodeGraph::IndexOf(int64_t id) const {
  const auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                                   [](const Node& node, int64_t value) { return node.id < value; });
  if (it == nodes.end() || it->id != id) throw std::logic_error("core: node " + std::to_string(id) + " is gone");
  return static_cast<int>(it - nodes.begin());
}

Se2 NodeGraph::Correction(int k) const { return graph.pose(k) * nodes[static_cast<size_t>(k)].T_odom_node.inverse(); }

Se2 NodeGraph::DecidedPose(const internal::PoseGraph2d& poses, int64_t host_id, const Se2& T_host_node) const {
  return poses.pose(IndexOf(host_id)) * T_host_node;
}

void NodeGraph::RescaleOdometryEdges(double scale, internal::PoseGraph2d* poses) const {
  for (size_t e = 0; e < poses->edges().size(); ++e) {
    const int64_t id = poses->edges()[e].tag;
    if (id >= 0) poses->set_measurement(e, OdometryMotion(nodes[static_cast<size_t>(IndexOf(id))], scale));
  }
}

Se2 OdometryMotion(const Node& node, double scale) {
  Se2 motion = Scaled(node.T_previous_node, scale);
  motion.yaw_rad = NormalizeAngle(motion.yaw_rad + node.yaw_adjust_rad);
  return motion;
}

}  // namespace core
}  // namespace wb
