#pragma once

// A timestamped pose list and its TUM text form, the trajectory exchange
// format of the bench (ground truth, odometry and SLAM estimate written as
// separate files on one time base: [tum-rgbd]; [evo: evo/tools/file_interface.py]).
//
// TUM line: `stamp_s tx ty tz qx qy qz qw` -- seconds, metres, scalar-last
// unit quaternion of T_world_robot, exactly 8 fields separated by single
// spaces, no trailing space; lines starting with '#' are comments. This is
// what evo's read_tum_trajectory_file accepts.

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

namespace wb {

struct StampedPose {
  double stamp_s = 0.0;  // time of the pose, seconds on the run's time base
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
};

// Poses in time order. WriteTum and ReadTum require strictly increasing
// stamps; an associated trajectory (metrics.h) may repeat a pose.
using Trajectory = std::vector<StampedPose>;

// Writes 'trajectory' as TUM text. 'comment' (may be empty; may hold several
// lines separated by '\n') is written first, each line prefixed with "# ".
// Number format, fixed so that equal trajectories give equal bytes:
//   - stamp: fixed notation with 9 decimals (1 ns, our choice);
//   - position and quaternion: shortest text that parses back to the same
//     double, so positions and quaternions round-trip exactly;
//   - quaternion normalised with w >= 0 (q and -q are the same rotation).
// The text goes to '<path>.partial-<pid>' first and is renamed onto 'path'
// only when complete, so a failed write never leaves a truncated file.
// Throws std::invalid_argument if a stamp or pose is not finite, the rotation
// part is not a rotation, or the stamps written would not strictly increase;
// std::runtime_error if the file cannot be written.
void WriteTum(const std::string& path, const Trajectory& trajectory,
              const std::string& comment = "");

// Poses produced in order, for a trajectory too long to hold (a replay's, read
// back from disk): each call hands every pose to the callback.
using PoseStream = std::function<void(const std::function<void(const StampedPose&)>&)>;
// The same, written as the poses come.
void WriteTum(const std::string& path, const PoseStream& poses, const std::string& comment = "");

// Reads a TUM file with evo's rules, made strict. Rejects, with
// std::runtime_error "<path>:<line>: <what>; expected <what>":
//   - lines longer than kMaxTumLineBytes, '\r' (CRLF files), empty lines;
//   - a field count other than 8, empty fields (two spaces), leading or
//     trailing spaces, tabs;
//   - text that is not a complete decimal number, NaN, infinities;
//   - a quaternion whose norm differs from 1 by more than kTumQuaternionNormTolerance
//     (it is then normalised);
//   - stamps that do not strictly increase;
//   - a file without poses, or one that cannot be opened.
Trajectory ReadTum(const std::string& path);

// Longest accepted TUM line, bytes without the '\n'. A pose line of 8 doubles
// in evo's %.18e format is about 200 bytes; anything near the cap is garbage.
constexpr size_t kMaxTumLineBytes = 4096;
// | |q| - 1 | accepted by ReadTum: quaternions printed with 9+ significant
// digits pass, a wrong column order (a position read as a quaternion) does not.
constexpr double kTumQuaternionNormTolerance = 1e-6;

}  // namespace wb
