#include "slam/core/tip_store.h"

namespace wb {
namespace core {

void TipStore::Store(const std::vector<Eigen::Vector3d>& tips_node_m, Node* node) {
  node->tips_first = tips_.size();
  for (const Eigen::Vector3d& p : tips_node_m) tips_.Append({{p.x(), p.y(), p.z()}});
  node->tips_count = tips_.size() - node->tips_first;
}

internal::Cloud TipStore::Read(size_t first, size_t count) const {
  tips_.ReadRange(first, count, &records_);
  internal::Cloud tips_node_m;
  tips_node_m.reserve(records_.size());
  for (const TipRecord& r : records_) tips_node_m.emplace_back(r.xyz[0], r.xyz[1], r.xyz[2]);
  return tips_node_m;
}

}  // namespace core
}  // namespace wb
