add_library(wb_slam
  estimator.cc
)
# slam/ depends on no other folder of the bench: estimators see EstimatorFrame only.
target_include_directories(wb_slam PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
