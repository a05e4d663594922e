# "exec:COMMAND": an estimator that is a program of its own, spoken to over a
# line protocol (external_protocol.h, docs/external_estimators.md).
add_library(wb_slam_external
  child_process.cc
  external_estimator.cc
  external_protocol.cc
)
target_include_directories(wb_slam_external PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_external PUBLIC wb_common Eigen3::Eigen nlohmann_json::nlohmann_json)
wb_forbid_bullet(wb_slam_external)
