#pragma once

// Every closed node's tips, in its frame, kept on disk (common/record_spool.h):
// a node's tips are read again only when a scan or a loop target covers it,
// and for the map, so a long run's tips do not grow the memory.

#include <cstddef>
#include <vector>

#include "common/record_spool.h"
#include "slam/core/node_graph.h"
#include "slam/internal/registration.h"

namespace wb {
namespace core {

class TipStore {
 public:
  // Stores the tips as the node's: sets its tips_first and tips_count.
  void Store(const std::vector<Eigen::Vector3d>& tips_node_m, Node* node);
  // Records [first, first + count).
  internal::Cloud Read(size_t first, size_t count) const;
  internal::Cloud NodeTips(const Node& node) const { return Read(node.tips_first, node.tips_count); }

 private:
  struct TipRecord {
    double xyz[3];
  };
  RecordSpool<TipRecord> tips_{"core keyframe tips"};
  mutable std::vector<TipRecord> records_;  // Read's buffer
};

}  // namespace core
}  // namespace wb
