#pragma once

// Stage 2 of "core": local scans, one per contact episode (a box or wall
// passing the whiskers). The nodes of an episode, placed with the scaled
// odometry, give a scan of hundreds of tips instead of a few per frame, in the
// frame of its last node with tips (the anchor the loop edges end at).

#include <optional>
#include <string>

#include "common/fields.h"
#include "slam/core/node_graph.h"
#include "slam/core/tip_store.h"

namespace wb {

// A 0.2 m box meets the 0.525 m long whisker field over about 0.75 m of travel
// (docs/tracks.md, docs/whiskers.md).
struct ScanOptions {
  double scan_end_gap_m = 0.3;     // contact-free travel that ends an episode
  double scan_max_length_m = 1.5;  // longer episodes (walls) are cut
  int scan_min_points = 40;        // fewer tips constrain little (GICP takes 20 neighbours, [ndt-omp: gicp_omp.h])

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(scan_end_gap_m, "contact-free travel that ends an episode"));
    v(WB_FIELD(scan_max_length_m, "travel at which an episode is cut"));
    v(WB_FIELD(scan_min_points, "fewest tips of a scan tried for loop closures"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

struct Scan {
  int first = 0;   // the episode's nodes, first..last
  int last = 0;
  int anchor = 0;  // the last node with tips: the scan's frame
  internal::Cloud tips_anchor_m;
};

class ScanBuilder {
 public:
  explicit ScanBuilder(const ScanOptions& options) : options_(options) {}

  // A frame with contacts at this travel, node 'node' the latest: it opens an
  // episode if none is open.
  void Touch(int node, double travel_m);
  // The first node of the open episode, -1 if none is open.
  int open_first() const { return first_; }
  // A node before the open episode left the graph: the indices move down by one.
  void NodeRemoved();
  // Called once a node is closed (the nodes but the latest are): ends the
  // episode after a contact-free stretch or when it grew too long, and returns
  // its scan at this scale unless it has too few tips.
  std::optional<Scan> EndEpisode(const std::vector<Node>& nodes, const TipStore& tips, double travel_m, double scale);

 private:
  ScanOptions options_;
  int first_ = -1;
  double last_contact_travel_m_ = 0.0;
};

}  // namespace core
}  // namespace wb
