#pragma once

// lidarslam_ros2's loop-candidate rule (graph_based_slam searchLoop
// [lidarslam-ros2: graph_based_slam_component.cpp]) on its own, so that the
// "thesis" baseline keeps the original's rule and a test says so.

#include <Eigen/Core>
#include <vector>

namespace wb {

// What searchLoop reads of a submap: its front-end position and the distance
// the front end had travelled when it made it (SubMap.distance).
struct ThesisSubmapPlace {
  Eigen::Vector3d position_world_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;
};

// A loop search of the latest submap: the candidate and the submaps
// first_target..last_target whose clouds make the registration's target.
struct ThesisLoopTarget {
  int candidate = -1;  // -1: no candidate, no registration
  int first_target = 0;
  int last_target = -1;
};

// The candidate is the nearest submap (the first of equals) that the latest,
// submaps.back(), travelled more than distance_loop_closure_m from and lies
// closer than range_of_searching_loop_closure_m to; every submap is tried, the
// latest too (it fails the travel test). The target is the candidate and
// search_submap_num submaps either side, so it holds the latest submap when the
// candidate is one of the last search_submap_num: the latest then matches
// itself, close to the identity. The window is clipped to the submaps there
// are: the original skips indices below 0 and reads past the end of its array
// beyond the latest (undefined behaviour in C++).
ThesisLoopTarget FindThesisLoopTarget(const std::vector<ThesisSubmapPlace>& submaps, double distance_loop_closure_m,
                                      double range_of_searching_loop_closure_m, int search_submap_num);

}  // namespace wb
