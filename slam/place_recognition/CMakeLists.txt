# Place recognition from the raw whisker fields and its spin calibration.
add_library(wb_slam_place_recognition place_recognition.cc)
target_include_directories(wb_slam_place_recognition PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_place_recognition PUBLIC wb_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE wb_slam_internal)
wb_forbid_bullet(wb_slam_place_recognition)
