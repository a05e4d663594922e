#include "whisker_model/whisker_layout.h"

#include <cmath>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {

bool WhiskerLayoutOptions::IsValid(std::string* why) const {
  if (!RequirePositive(mast_length_m, "mast_length_m", why) ||
      !RequirePositive(pitch_m, "pitch_m", why)) {
    return false;
  }
  for (size_t k = 0; k + 1 < bottom_array_y_m.size(); ++k) {
    const double left_m = bottom_array_y_m[k], right_m = bottom_array_y_m[k + 1];
    if (!Require(left_m > right_m,
                 "bottom_array_y_m must decrease from left to right, got " + NumberText(left_m) + " then " +
                     NumberText(right_m),
                 why)) {
      return false;
    }
  }
  return RequirePositive(bottom_pivot_height_m, "bottom_pivot_height_m", why) &&
         RequirePositive(side_array_y_m, "side_array_y_m", why) &&
         RequirePositive(side_pivot_height_m, "side_pivot_height_m", why) &&
         // From horizontal (pi/2) to straight down (pi), see MakeRm3WhiskerLayout.
         RequireIn(side_tilt_rad, 0.5 * M_PI, M_PI, "[pi/2, pi]", "side_tilt_rad", why);
}

std::array<WhiskerMount, kNumWhiskers> MakeRm3WhiskerLayout(const WhiskerLayoutOptions& options) {
  ThrowUnlessValid(__func__, options);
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
