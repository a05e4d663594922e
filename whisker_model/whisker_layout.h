#pragma once

// Where the 64 whiskers of the RM3 sit on the robot
// [rm3-gazebo: config/simulation_parameters.yaml, URDF].
//
// Indexing: whisker = array * 8 + column. Arrays 0..5 are the bottom arrays,
// ordered from left (y = +0.20 m) to right (y = -0.20 m); array 6 is the left
// side array, array 7 the right side array. Column 0 is the rearmost whisker.

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace wb {

inline constexpr int kNumArrays = 8;
inline constexpr int kWhiskersPerArray = 8;
inline constexpr int kNumWhiskers = kNumArrays * kWhiskersPerArray;
inline constexpr int kNumBottomArrays = 6;

constexpr int WhiskerIndex(int array, int column) { return array * kWhiskersPerArray + column; }
constexpr int ArrayOf(int whisker) { return whisker / kWhiskersPerArray; }
constexpr int ColumnOf(int whisker) { return whisker % kWhiskersPerArray; }

struct WhiskerMount {
  // Whisker frame in the robot frame: origin at the hinge pivot, z along the
  // mast at rest (pointing from the pivot to the tip), x along the array.
  Eigen::Isometry3d T_robot_whisker = Eigen::Isometry3d::Identity();
  double mast_length_m = 0.15;
};

struct WhiskerLayoutOptions {
  // Mast length, bottom and side alike (RM3_gazebo simulation_parameters.yaml).
  double mast_length_m = 0.15;
  // Pitch along an array (RM3_gazebo whisker_x_bias 0.075).
  double pitch_m = 0.075;
  // Array x offset of column 3 (visualiser base [-0.0345 + (col-3)*0.075, ...]).
  double column3_x_m = -0.0345;
  // Bottom array y positions, left to right (simulation_parameters.yaml).
  std::array<double, kNumBottomArrays> bottom_array_y_m = {0.20, 0.12, 0.04, -0.04, -0.12, -0.20};
  // Pivot height of the bottom arrays above flat ground. Chosen so the tips
  // clear the floor by 4 cm at rest and sweep over the 8-10 cm boxes
  // (thesis 3.2.1) with 43-53 degrees of deflection; the Gazebo model's
  // z = 0.285 is relative to a base link whose height is not published.
  double bottom_pivot_height_m = 0.19;
  // Side arrays on the chassis flanks (chassis 0.8 m wide), pointing outward
  // and down by (pi - 2.15) rad from the horizontal mirror of "down"
  // (RM3_gazebo tilt 2.15 rad about x), so their tips reach the 0.3 m walls.
  double side_array_y_m = 0.40;
  double side_pivot_height_m = 0.25;
  double side_tilt_rad = 2.15;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// The 64 mounts for the given options. Throws std::invalid_argument for invalid options.
std::array<WhiskerMount, kNumWhiskers> MakeRm3WhiskerLayout(const WhiskerLayoutOptions& options = {});

}  // namespace wb
