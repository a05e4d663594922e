#pragma once

// Every parameter of "core", one options struct per stage (each in its
// stage's header, with where its defaults come from). The JSON names are the
// stages' field names, flat (keyframe_distance_m, ..., scale_min_groups).

#include <string>

#include "slam/core/heading_drift_tracker.h"
#include "slam/core/keyframer.h"
#include "slam/core/loop_candidates.h"
#include "slam/core/loop_verifier.h"
#include "slam/core/place_gate.h"
#include "slam/core/pose_graph_options.h"
#include "slam/core/revisit_merger.h"
#include "slam/core/scale_tracker.h"
#include "slam/core/scan_builder.h"

namespace wb {

struct CoreOptions {
  KeyframerOptions keyframer;
  ScanOptions scans;
  LoopCandidateOptions loop_candidates;
  VerificationOptions verification;
  PoseGraphOptions pose_graph;
  RevisitMergeOptions merging;
  PlaceGateOptions place_gate;
  HeadingDriftTrackerOptions heading_drift;
  ScaleTrackerOptions scale;

  template <class V>
  void Visit(V& v) {
    keyframer.Visit(v);
    scans.Visit(v);
    loop_candidates.Visit(v);
    verification.Visit(v);
    pose_graph.Visit(v);
    merging.Visit(v);
    place_gate.Visit(v);
    heading_drift.Visit(v);
    scale.Visit(v);
  }
  bool IsValid(std::string* why) const;
};

}  // namespace wb
