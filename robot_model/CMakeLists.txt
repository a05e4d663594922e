add_library(wb_robot_model
  calibration_places.cc
  kinematics.cc
  odometry.cc
  path_follower.cc
  rm3_robot.cc
  simulation.cc
  tracks.cc
  whisker_configurations.cc
)
target_link_libraries(wb_robot_model PUBLIC wb_whisker_model nlohmann_json::nlohmann_json)
