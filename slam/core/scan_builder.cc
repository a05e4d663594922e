#include "slam/core/scan_builder.h"

#include "common/option_rules.h"

namespace wb {

bool ScanOptions::IsValid(std::string* why) const {
  return RequirePositive(scan_end_gap_m, "scan_end_gap_m", why) &&
         RequirePositive(scan_max_length_m, "scan_max_length_m", why) &&
         RequireAtLeast(scan_min_points, 1, "scan_min_points", why);
}

namespace core {

void ScanBuilder::Touch(int node, double travel_m) {
  last_contact_travel_m_ = travel_m;
  if (first_ < 0) first_ = node;
}

void ScanBuilder::NodeRemoved() {
  if (first_ >= 0) --first_;
}

std::optional<Scan> ScanBuilder::EndEpisode(const std::vector<Node>& nodes, const TipStore& tips, double travel_m,
                                            double scale) {
  if (first_ < 0) return std::nullopt;
  const int last_closed = static_cast<int>(nodes.size()) - 2;
  const bool ended = travel_m - last_contact_travel_m_ >= options_.scan_end_gap_m;
  const bool too_long = travel_m - nodes[static_cast<size_t>(first_)].travel_m >= options_.scan_max_length_m;
  if (!ended && !too_long) return std::nullopt;
  Scan scan;
  scan.first = first_;
  scan.last = last_closed;
  first_ = -1;
  scan.anchor = last_closed;
  while (scan.anchor > scan.first && nodes[static_cast<size_t>(scan.anchor)].tips_count == 0) --scan.anchor;
  // Node poses along the episode from the scaled odometry, then in the anchor's frame.
  std::vector<Se2> T_first_node(1);
  for (int n = scan.first + 1; n <= last_closed; ++n) {
    T_first_node.push_back(T_first_node.back() * Scaled(nodes[static_cast<size_t>(n)].T_previous_node, scale));
  }
  const Se2 T_anchor_first = T_first_node[static_cast<size_t>(scan.anchor - scan.first)].inverse();
  for (int n = scan.first; n <= last_closed; ++n) {
    const Se2 T_anchor_node = T_anchor_first * T_first_node[static_cast<size_t>(n - scan.first)];
    for (const Eigen::Vector3d& p : tips.NodeTips(nodes[static_cast<size_t>(n)])) {
      scan.tips_anchor_m.push_back(T_anchor_node * p);
    }
  }
  if (static_cast<int>(scan.tips_anchor_m.size()) < options_.scan_min_points) return std::nullopt;
  return scan;
}

}  // namespace core
}  // namespace wb
