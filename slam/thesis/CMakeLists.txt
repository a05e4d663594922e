# "thesis": the lidarslam_ros2 pipeline as the thesis adapted it.
add_library(wb_slam_thesis thesis_estimator.cc thesis_loop_target.cc)
target_include_directories(wb_slam_thesis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_thesis PUBLIC wb_slam_internal)
wb_forbid_bullet(wb_slam_thesis)
