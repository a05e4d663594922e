find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration filters)
find_package(Ceres REQUIRED)

add_library(wb_slam
  core_estimator.cc
  estimator.cc
  internal/heading_drift.cc
  internal/odometry_scale.cc
  internal/pose_graph.cc
  internal/registration.cc
  place_recognition.cc
  thesis_estimator.cc
)
# slam/ depends on no other folder of the bench but common/: estimators see EstimatorFrame only.
target_include_directories(wb_slam PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam PUBLIC wb_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE Ceres::ceres ${PCL_LIBRARIES})
# Only internal/registration.cc includes PCL headers (slow to compile; the CI machine has 2 cores).
target_include_directories(wb_slam SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(wb_slam PRIVATE ${PCL_DEFINITIONS})
# GCC 12 flags Eigen's Umeyama as instantiated by PCL's registration templates (-Warray-bounds, a known false positive).
set_source_files_properties(internal/registration.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
wb_forbid_bullet(wb_slam)
