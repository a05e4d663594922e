#pragma once

// The thesis tracks [thesis: sec. 3.2.1] as timed reference
// trajectories, plus the seeded random track (section 4.2) and the spin on the
// spot (second seed paper). Geometry, in the world frame of physics/arena.h
// (origin at the common start, x forward at the start); drawn in docs/tracks.md:
//
//   loop   clockwise rounded rectangle: straights y = 0 (x 0..4.5), x = 5.5
//          (y -1..-2.5), y = -3.5 (x 4.5..0), x = -1 (y -2.5..-1), corner radius 1 m;
//          18.28 m. The "circle" track of the thesis: four right turns.
//   u      the loop's first two turns and the bottom straight to x = 0, then
//          the same way back driving in reverse; 2 x 13.64 m.
//   eight  the loop, but at the fourth corner a full left circle of radius 1 m
//          (centre (-2, -1)) before the last right turn home; 24.57 m.
//   line   on y = 1.02: 3.5 m forward, 7 m in reverse, 3.5 m forward; 14 m.
//   random seeded sequence of the loop, U and eight, each driven forwards or
//          retraced in reverse (the thesis's random run combined "elements of
//          various tracks"); --loops elements.
//   spin   two full turns on the spot at the start pose (after
//          spin_warmup_turns more).
//
// Speeds: 0.2 m/s along the path (the RM3 at 42 RPM), 0.3 rad/s when spinning,
// trapezoidal ramps at 0.2 m/s^2 where the robot starts, stops or reverses.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wb {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// One piece of a path. `reverse`: the robot drives backwards (yaw stays, travel
// direction = yaw + pi). Arc: the yaw turns by `angle_rad` (positive = left),
// radius `radius_m`. Turn: on the spot by `angle_rad`.
struct TrackPiece {
  enum class Kind { kStraight, kArc, kTurn };
  Kind kind = Kind::kStraight;
  double length_m = 0.0;   // straight
  double radius_m = 0.0;   // arc
  double angle_rad = 0.0;  // arc, turn
  bool reverse = false;
};

struct TrackOptions {
  std::string name = "circle";  // line, circle, u_shape, eight, random, spin
  int loops = 3;                // repeats; for "random" the number of elements
  // For "random": its layout. The simulation keeps the default, so the random
  // track is one route whatever a dataset's --seed (which seeds the noise).
  uint64_t seed = 0;
  double speed_mps = 0.2;
  double spin_rate_radps = 0.3;
  double accel_mps2 = 0.2;
  double spin_accel_radps2 = 0.3;
  double settle_s = 2.0;  // standing still at the start (and end): gyro bias estimation
  // Spin: full turns before the two of the behaviour. Whiskers remember: a
  // mast riding a box top keeps the direction it came with until it drops off,
  // so the first turn from standing reads what the arrival left, the next ones
  // what the turn before left. One turn more brings every mast into the state
  // it repeats turn after turn (docs/place_recognition.md).
  int spin_warmup_turns = 0;
  // Where the track begins, in the world frame; unset: the track's own start
  // (the common start, or (0, 1.02) for the line). Calibration spins use it.
  std::optional<Pose2> start;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// A reference sample: pose, its time derivative in the robot frame, and the
// index of the loop it belongs to (0-based).
struct TrackSample {
  Pose2 pose;
  double vx_mps = 0.0, vy_mps = 0.0, wz_radps = 0.0;
  int loop = 0;
};

class Track {
 public:
  const std::string& name() const { return name_; }
  double duration_s() const { return duration_s_; }
  double length_m() const { return length_m_; }
  const Pose2& start() const { return start_; }
  int loops() const { return loops_; }
  TrackSample At(double t_s) const;
  // When the reference has turned `turned_rad` on the spot, summed over the
  // turns on the spot from the start (exact, from the speed profile);
  // duration_s() if it never turns that far.
  double TimeAfterTurning_s(double turned_rad) const;
  // Start times of the loops, for per-loop metrics.
  const std::vector<double>& loop_start_s() const { return loop_start_s_; }

 private:
  friend Track MakeTrack(const TrackOptions& options);
  // A run of pieces driven without stopping, with a trapezoidal speed profile
  // over its length (metres, or radians for a turn on the spot).
  struct Segment {
    std::vector<TrackPiece> pieces;
    std::vector<double> piece_start;  // distance (or angle) where each piece begins
    std::vector<Pose2> piece_pose;    // pose where each piece begins
    std::vector<int> piece_loop;
    double t0_s = 0.0, duration_s = 0.0, total = 0.0, peak_rate = 0.0, accel = 0.0;
    bool turn = false;
    double ProgressAt(double tau_s, double* rate) const;
    double TimeAt(double progress) const;
  };
  // Groups the pieces (each with the loop it belongs to) into segments from
  // the start pose: a new one wherever the robot must stop (direction
  // reversal, or a change between driving and turning on the spot). Sets the
  // duration and the length.
  void AddSegments(const std::vector<std::pair<TrackPiece, int>>& pieces, const TrackOptions& options);
  // The start time of every loop, from the segments.
  void FindLoopStarts();
  std::string name_;
  Pose2 start_;
  int loops_ = 0;
  double duration_s_ = 0.0;
  double length_m_ = 0.0;
  std::vector<Segment> segments_;
  std::vector<double> loop_start_s_;
};

// Throws std::invalid_argument for invalid options.
Track MakeTrack(const TrackOptions& options);
const std::vector<std::string>& TrackNames();

// Pieces of one loop of a named track (not random/spin), and their retrace.
std::vector<TrackPiece> LoopPieces(const std::string& name);
std::vector<TrackPiece> Retrace(const std::vector<TrackPiece>& pieces);

}  // namespace wb
