#include "simulator/calibration_places.h"

#include <stdexcept>

namespace wb {

namespace {

// The spin (tracks.h): 2 s standing, then one warm-up turn and the two turns
// of the behaviour, 6 pi at 0.3 rad/s with 1 s ramps: the warm-up ends at
// about 23.4 s, the novel turn at 44.4 s, the familiar one at 65.3 s. The
// intruder comes in a quarter of the way into the familiar turn and leaves
// before its end.
constexpr double kIntruderIn_s = 50.0;
constexpr double kIntruderArrives_s = 52.0;
constexpr double kIntruderLeaves_s = 56.0;
constexpr double kIntruderOut_s = 58.0;

// A 0.2 m box slid in from 1 m away (on the side away from the
// place's box) to `(x_m, y_m)` and back out.
MovingObstacle Intruder(double x_m, double y_m) {
  MovingObstacle m;
  m.kind = ObstacleKind::kBox20x20x8;
  m.path = {{kIntruderIn_s, x_m + 1.0, y_m},
            {kIntruderArrives_s, x_m, y_m},
            {kIntruderLeaves_s, x_m, y_m},
            {kIntruderOut_s, x_m + 1.0, y_m}};
  return m;
}

}  // namespace

const std::vector<CalibrationPlace>& CalibrationPlaces() {
  // Box positions from ThesisArenaLayout (physics/arena.cc). The spin centre
  // lies 4.5 cm inside one edge of a 0.2 m box, so that every mast leaves the
  // box top once a turn (the innermost masts circle at 5.3 cm): centred, the
  // masts riding the top all along read what their history left them, as a
  // frictionless tip (MastOptions::friction) has no preferred direction. The
  // far corners (0.184 m) stay inside the screws' free circle of 0.227 m. The
  // layout has three such boxes for four places, so B2 shares S1's box at
  // another edge. B2 was first at a long edge of the 10 cm tall 0.3 m box,
  // where three masts can lie on the top or be caught against the side, and
  // its calibration was rightly flagged (docs/place_recognition.md). Each
  // place's neighbours are beyond the chassis corner radius (0.62 m).
  // Intruders come to the open side, 0.17 m from the centre.
  static const std::vector<CalibrationPlace> places = {
      {"B1", "bricks", "over an edge of the 0.2 m box on the loop's top straight", {1.255, 0.0, 0.0}, {}, true},
      {"B2", "bricks", "over the top edge of the 0.2 m box on the line track", {2.8, 1.075, 0.0}, {}, true},
      {"S1", "spoiled", "over the 0.2 m box on the line track; a box slides in during the second turn",
       {2.855, 1.02, 0.0}, {Intruder(3.025, 1.02)}, false},
      {"S2", "spoiled", "over the 0.2 m box on the loop's bottom straight; a box slides in during the second turn",
       {2.255, -3.5, 0.0}, {Intruder(2.425, -3.5)}, false},
      {"W1", "wall", "0.7 m from the 0.4 m tall wall left of the line track", {0.8, 0.765, 0.0}, {}, false},
      {"W2", "wall", "0.7 m from the wall inside the loop's left straight", {0.32, -2.0, 0.0}, {}, false},
      {"F1", "floor", "bare floor beyond the eight's left circle", {-3.0, -3.5, 0.0}, {}, false},
      {"F2", "floor", "bare floor in the middle of the loop", {2.2, -1.6, 0.0}, {}, false},
  };
  return places;
}

const CalibrationPlace& FindCalibrationPlace(const std::string& name) {
  std::string names;
  for (const CalibrationPlace& p : CalibrationPlaces()) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown calibration place '" + name + "': expected one of " + names);
}

SimulationOptions CalibrationSpinOptions(const CalibrationPlace& place, uint64_t seed) {
  SimulationOptions options;
  options.seed = seed;
  options.track.name = "spin";
  options.track.loops = 1;
  options.track.start = place.pose;
  options.track.spin_warmup_turns = 1;
  options.arena.moving_obstacles = place.moving_obstacles;
  return options;
}

}  // namespace wb
