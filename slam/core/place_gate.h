#pragma once

// Part of stage 4 of "core", off by default: place recognition
// (place_recognition.h) as one more test of a loop candidate, before ICP,
// which costs far more. The scan must look like the target pass in the raw
// whisker fields too.

#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/core/loop_candidates.h"
#include "slam/core/node_graph.h"
#include "slam/place_recognition/place_recognition.h"

namespace wb {

struct PlaceGateOptions {
  // Passes when the best difference score between the touching templates of
  // scan and target is at most this; take a spin calibration's s_thresh.
  // <= 0 switches the test off, the default: the geometry alone decides, and
  // EstimatorFrame::readings are not used.
  double place_threshold = 0.0;
  int place_window_frames = 5;  // frames per template (SuperTemplateOptions); the calibration's window

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(place_threshold, "highest difference score of a recognised place; <= 0: no place test"));
    v(WB_FIELD(place_window_frames, "frames per super template"));
  }
  bool IsValid(std::string* why) const;
};

namespace core {

class PlaceGate {
 public:
  explicit PlaceGate(const PlaceGateOptions& options);

  bool on() const { return options_.place_threshold > 0.0; }
  // Every frame's readings while the gate is on.
  void AddFrame(const std::vector<NormalisedReading>& readings) { templates_.AddFrame(readings); }
  // A new node, made at a frame with or without contacts: the template of the
  // window ending at that frame.
  void Stamp(bool touching, Node* node) const;
  // Whether the candidate's target pass (the nodes before scan_first within
  // its target window) does not look like the scan (nodes scan_first..scan_last).
  bool Rejects(const std::vector<Node>& nodes, int scan_first, int scan_last, int candidate,
               const LoopCandidateOptions& window) const;

 private:
  PlaceGateOptions options_;
  SuperTemplateBuilder templates_;
};

// The best difference score (eq. 1) between a touching template of the scan
// and one of the candidate's target pass; +infinity when either side has none.
double PlaceScore(const std::vector<Node>& nodes, int scan_first, int scan_last, int candidate,
                  const LoopCandidateOptions& window);

}  // namespace core
}  // namespace wb
