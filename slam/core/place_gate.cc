#include "slam/core/place_gate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/option_rules.h"

namespace wb {

bool PlaceGateOptions::IsValid(std::string* why) const {
  return RequireAtLeast(place_window_frames, 1, "place_window_frames", why);
}

namespace core {

namespace {

SuperTemplateOptions TemplateOptions(const PlaceGateOptions& o) {
  SuperTemplateOptions t;
  t.window_frames = o.place_window_frames;
  return t;
}

}  // namespace

PlaceGate::PlaceGate(const PlaceGateOptions& options) : options_(options), templates_(TemplateOptions(options)) {}

void PlaceGate::Stamp(bool touching, Node* node) const {
  node->place_template = templates_.Current();
  node->place_touching = touching;
}

bool PlaceGate::Rejects(const std::vector<Node>& nodes, int scan_first, int scan_last, int candidate,
                        const LoopCandidateOptions& window) const {
  return PlaceScore(nodes, scan_first, scan_last, candidate, window) > options_.place_threshold;
}

// Every pair, as eq. 2 takes the best of the memory: scan and target line up
// only within the drift correction (up to max_correction_m, two or three
// nodes), so the node at the scan node's place can be anywhere in the
// target. Touching templates only: a whisker at rest reads the same
// everywhere, so two contact-free templates would match at any two places.
double PlaceScore(const std::vector<Node>& nodes, int scan_first, int scan_last, int candidate,
                  const LoopCandidateOptions& window) {
  double best = std::numeric_limits<double>::infinity();
  for (int s = scan_first; s <= scan_last; ++s) {
    const Node& scan_node = nodes[static_cast<size_t>(s)];
    if (!scan_node.place_touching) continue;
    for (int n = 0; n < scan_first; ++n) {
      const Node& target_node = nodes[static_cast<size_t>(n)];
      if (!target_node.place_touching || !InTargetWindow(nodes, candidate, n, window)) continue;
      best = std::min(best, DifferenceScore(scan_node.place_template, target_node.place_template));
    }
  }
  return best;
}

}  // namespace core
}  // namespace wb
