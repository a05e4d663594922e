# "core": our whisker SLAM.
add_library(wb_slam_core core_estimator.cc)
target_include_directories(wb_slam_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_core PUBLIC wb_slam_internal wb_slam_place_recognition)
wb_forbid_bullet(wb_slam_core)
