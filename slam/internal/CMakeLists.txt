find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration filters)
find_package(Ceres REQUIRED)

# What the estimators share: SE(2), the pose graph (Ceres), registration (PCL),
# the voxel map, keyframe correction, heading drift and odometry scale.
add_library(wb_slam_internal
  heading_drift.cc
  odometry_scale.cc
  pose_graph.cc
  registration.cc
)
target_include_directories(wb_slam_internal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wb_slam_internal PUBLIC wb_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE Ceres::ceres ${PCL_LIBRARIES})
# Only registration.cc includes PCL headers (slow to compile; the CI machine has 2 cores).
target_include_directories(wb_slam_internal SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(wb_slam_internal PRIVATE ${PCL_DEFINITIONS})
# GCC 12 flags Eigen's Umeyama as instantiated by PCL's registration templates (-Warray-bounds, a known false positive).
set_source_files_properties(registration.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
wb_forbid_bullet(wb_slam_internal)
