# "core": our whisker SLAM, one file per stage (slam/README.md).
add_library(wb_slam_core
  core_estimator.cc
  core_options.cc
  heading_drift_tracker.cc
  keyframer.cc
  loop_candidates.cc
  loop_verifier.cc
  node_graph.cc
  place_gate.cc
  pose_graph_options.cc
  revisit_merger.cc
  scale_tracker.cc
  scan_builder.cc
  tip_store.cc
)
target_include_directories(wb_slam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_core PUBLIC wb_slam_internal wb_slam_place_recognition)
wb_forbid_bullet(wb_slam_core)
