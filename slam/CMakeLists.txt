# slam/: the estimator interface, the factory (MakeEstimator) and the odometry
# estimator; each estimator and the shared machinery below in its own library.
# slam/ depends on no other folder of the bench but common/: estimators see EstimatorFrame only.
add_subdirectory(internal)
add_subdirectory(place_recognition)
add_subdirectory(core)
add_subdirectory(thesis)
add_subdirectory(external)

# The umbrella a user of MakeEstimator or place recognition links.
add_library(wb_slam estimator.cc odometry_estimator.cc)
target_include_directories(wb_slam PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam PUBLIC wb_common Eigen3::Eigen nlohmann_json::nlohmann_json wb_slam_core wb_slam_thesis
                      wb_slam_place_recognition wb_slam_internal wb_slam_external)
wb_forbid_bullet(wb_slam)
