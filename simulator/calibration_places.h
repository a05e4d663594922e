#pragma once

// Where the RM3 calibrates its place recognition: two full turns on the spot
// (the "spin" track) at eight places of the thesis arena, after the experiment of
// [jacobson2013: secs. IV-V] at eight places of an office and a car park. docs/place_recognition.md lists them.
//
//   bricks    spin centred just inside an edge of a 0.2 m box of
//             the layout: the bottom whiskers sweep over it, and the offset
//             makes the scene differ all the way round (centred, a square box
//             would look the same every 90 deg). The box must stay inside the
//             circle the screws leave free (0.227 m, the inner screw gap / 2).
//   wall      0.7 m from a wall: the chassis corners (0.62 m) clear it, and so
//             the side whiskers (0.525 m) cannot reach it either: for whiskers
//             this is as featureless as
//   floor     bare floor, nothing within reach.
//   spoiled   a brick place where a box slides in under the robot during the
//             second turn and out again (physics/arena.h MovingObstacle): the
//             paper's passers-by (Office-3 and Office-5).

#include <string>
#include <vector>

#include "simulator/simulation.h"

namespace wb {

struct CalibrationPlace {
  std::string name;  // "B1", "B2", "S1", "S2", "W1", "W2", "F1", "F2"
  std::string kind;  // "bricks", "spoiled", "wall", "floor"
  std::string description;
  Pose2 pose;        // spin centre and start heading, world frame
  std::vector<MovingObstacle> moving_obstacles;
  // What a calibration there should conclude: only the clean brick places
  // show the whiskers a scene that differs round the turn and repeats.
  bool expect_confident = false;
};

// The eight places, in the order above.
const std::vector<CalibrationPlace>& CalibrationPlaces();
// Throws std::invalid_argument naming the places there are.
const CalibrationPlace& FindCalibrationPlace(const std::string& name);

// One warm-up turn and the two turns of the behaviour on the spot at `place`
// (track "spin", one loop, tracks.h spin_warmup_turns), in the
// thesis arena plus the place's moving obstacles.
SimulationOptions CalibrationSpinOptions(const CalibrationPlace& place, uint64_t seed);

}  // namespace wb
