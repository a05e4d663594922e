#include "whisker_model/whisker_layout.h"

#include <cmath>

namespace wb {

std::array<WhiskerMount, kNumWhiskers> MakeRm3WhiskerLayout(const WhiskerLayoutOptions& options) {
  std::array<WhiskerMount, kNumWhiskers> mounts;
  // Whisker z (rest mast axis) points down for the bottom arrays: a rotation of
  // pi about the robot x axis keeps x along the array.
  const Eigen::Matrix3d R_robot_bottom = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int array = 0; array < kNumArrays; ++array) {
    for (int column = 0; column < kWhiskersPerArray; ++column) {
      WhiskerMount& mount = mounts[static_cast<size_t>(WhiskerIndex(array, column))];
      mount.mast_length_m = options.mast_length_m;
      const double x_m = options.column3_x_m + (column - 3) * options.pitch_m;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      if (array < kNumBottomArrays) {
        T.linear() = R_robot_bottom;
        T.translation() = Eigen::Vector3d(x_m, options.bottom_array_y_m[static_cast<size_t>(array)],
                                          options.bottom_pivot_height_m);
      } else {
        // Left array (6) tilts its masts towards +y, the right one (7) towards -y:
        // "down" turned by side_tilt_rad about x, so the mast points outward and
        // (pi - 2.15) rad = 33 deg below the horizontal.
        const double side = (array == kNumBottomArrays) ? 1.0 : -1.0;
        const double tilt_rad = side * (M_PI - options.side_tilt_rad);
        T.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()).toRotationMatrix() * R_robot_bottom;
        T.translation() = Eigen::Vector3d(x_m, side * options.side_array_y_m, options.side_pivot_height_m);
      }
      mount.T_robot_whisker = T;
    }
  }
  return mounts;
}

}  // namespace wb
