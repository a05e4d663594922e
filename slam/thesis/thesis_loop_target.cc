#include "slam/thesis/thesis_loop_target.h"

#include <algorithm>

namespace wb {

ThesisLoopTarget FindThesisLoopTarget(const std::vector<ThesisSubmapPlace>& submaps, double distance_loop_closure_m,
                                      double range_of_searching_loop_closure_m, int search_submap_num) {
  ThesisLoopTarget target;
  if (submaps.empty()) return target;
  const ThesisSubmapPlace& latest = submaps.back();
  double min_distance_m = 0.0;
  for (size_t i = 0; i < submaps.size(); ++i) {
    const double distance_m = (latest.position_world_m - submaps[i].position_world_m).norm();
    if (latest.distance_m - submaps[i].distance_m > distance_loop_closure_m &&
        distance_m < range_of_searching_loop_closure_m && (target.candidate < 0 || distance_m < min_distance_m)) {
      target.candidate = static_cast<int>(i);
      min_distance_m = distance_m;
    }
  }
  if (target.candidate < 0) return target;
  const int latest_index = static_cast<int>(submaps.size()) - 1;
  target.first_target = std::max(0, target.candidate - search_submap_num);
  target.last_target = std::min(latest_index, target.candidate + search_submap_num);
  return target;
}

}  // namespace wb
