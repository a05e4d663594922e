# The replay harness: a dataset through the sensor front end into one
# estimator, scored against ground truth, written as a run folder; the same
# front end's contacts exported for a ROS 2 SLAM (contact_export.h).
add_library(wb_replay
  contact_export.cc
  dataset_parameters.cc
  decoded_recording.cc
  frame_poses.cc
  metrics.cc
  metrics_options.cc
  replay_options.cc
  replay_run.cc
  rm3_bag_source.cc
  run_outputs.cc
  run_result.cc
  run_scoring.cc
  run_snapshot.cc
  sensor_front_end.cc
  trajectory_score.cc
)
target_link_libraries(wb_replay PUBLIC wb_io wb_slam wb_golden wb_robot_model wb_whisker_model wb_common
                      Eigen3::Eigen nlohmann_json::nlohmann_json)
wb_forbid_bullet(wb_replay)
