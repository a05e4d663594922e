# The RM3 as the estimation side knows it, Bullet-free: kinematics, the tracks
# and the follower with its driving error, the odometry and IMU noise model,
# the sensor frame record, the whisker configurations.
add_library(wb_robot_model
  driving_error.cc
  kinematics.cc
  odometry.cc
  path_follower.cc
  tracks.cc
  whisker_configurations.cc
)
target_link_libraries(wb_robot_model PUBLIC wb_whisker_model wb_common nlohmann_json::nlohmann_json)
wb_forbid_bullet(wb_robot_model)
