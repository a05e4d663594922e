#pragma once

// One whisker mast as a Bullet body on a spring hinge: two bending axes with
// springs and hard stops, twist and translation locked
// ([rm3-gazebo: urdf/whisker_snippets.xacro]; [bullet3: btGeneric6DofSpring2Constraint.h]).
//
// Sleeping masts. 64 spring hinges cost most of a physics step, yet at any time
// most masts hang free, at the spring's static equilibrium under gravity. Such
// a mast is taken out of the solver ("resting") and rides rigidly with the
// chassis at that equilibrium, computed in closed form; it is put back, at that
// pose and with the chassis' velocity, as soon as something comes within
// `activation_margin_m` of it. What this neglects is the swing of a free mast
// under chassis acceleration: m a L/2 / K = 0.1 mrad at 0.4 m/s^2, below one
// LSB of the Hall sensor. It is Bullet's own island sleeping, with a wake-up
// test that looks ahead instead of waiting for a collision.

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>

#include <Eigen/Geometry>

#include <string>

#include "physics/world.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

struct MastOptions {
  // Mast radius (RM3_gazebo whisker_snippets.xacro: cylinder r = 2 mm).
  double radius_m = 0.002;
  // Mast mass. A 2 mm polyamide mast weighs about 2 g (at a typical, unsourced 1140 kg/m^3); we
  // inflate it tenfold ("armature", as MuJoCo models do) so that the 5.7 N m/rad
  // spring stays below Bullet's silent stiffness clamp at 1 kHz:
  // K <= I/(16 dt^2) needs I >= 9.1e-5 kg m^2; 20 g gives I_pivot = 1.5e-4
  // [bullet3: btGeneric6DofSpring2Constraint.cpp]. Static deflection does not depend on it.
  double mass_kg = 0.020;
  // Bending spring of the hinge. RM3_gazebo sets 5.7 N m/rad, but its robot is
  // kinematic (planar_move): mast forces never act back on it. On our dynamic
  // robot a 5.7 N m/rad mast lifted 45 deg over a box edge pushes back with
  // about 25 N; with the 8-10 masts a box engages, that exceeds the screws'
  // traction and the robot stalls. Measured on the circle track
  // (docs/whiskers.md): it strays 0.6 m or stalls from 2.0 N m/rad up, follows
  // within 6 cm at 1.5 and 3 cm at 1.0. 0.5 is the value the odometry
  // calibration settled on together with the traction (docs/odometry.md): the
  // masts' push on the robot at the boxes is part of what makes the screws
  // slip. A 45 deg deflection still needs 2.6 N at the tip.
  double stiffness_Nm_per_rad = 0.5;
  // How the spring acts. A silicone hinge is axisymmetric: torque k theta
  // about the axis that tilts the mast back, theta its angle off the rest
  // axis in any direction (the spring is then an applied torque,
  // ApplySpringTorque, and Spring2 keeps only the damping). false: Bullet's
  // Spring2 springs on the two joint angles (a, b) of u = Rx(a) Ry(b) z, as
  // RM3_gazebo has them; they agree only to second order: at 0.8 rad they bend
  // a mast 5 % less on the diagonal, and one pressed onto a box top gets four
  // stable directions along the joint axes and takes whichever its history
  // leads it to, so its readings differ from pass to pass (docs/whiskers.md).
  bool axisymmetric_hinge = true;
  // Damping as a ratio of critical. RM3_gazebo's 2.0 N m s/rad is far above the
  // clamp I/dt = 0.15 [bullet3: btGeneric6DofSpring2Constraint.cpp]: we damp critically, so a released
  // mast settles within a few periods (9 Hz natural frequency at K = 0.5) without ringing.
  double damping_ratio = 1.0;
  // Hard stops of the silicone housing; RM3_gazebo's limits are +-pi/2, the
  // housing stops a real mast earlier.
  double max_deflection_rad = 1.3;
  // Contact friction of the mast (RM3_gazebo mu = 0): a frictionless tip slides
  // over obstacles instead of jamming as a strut (seen in our own Bullet runs).
  double friction = 0.0;
  // Distance below which a manifold point counts as touching (WHISKiT uses 0.5 mm).
  double contact_distance_m = 5e-4;
  // Resting masts: a mast that cannot reach anything within this margin of its
  // rest pose, and has settled, rides with the chassis instead of being solved
  // (see WhiskerMast). At 0.2 m/s and a 100 Hz check the robot moves 2 mm
  // between checks.
  double activation_margin_m = 0.03;
  double settled_deflection_rad = 1e-3;
  double settled_rate_radps = 0.05;

  // Mechanical faults (sensor_faults.h). A broken hinge keeps only the rub of
  // the torn silicone: a tenth of the critical damping of the loose mast as a
  // pendulum (gravity stiffness m g L/2 = 0.015 N m/rad, I = 1.5e-4 kg m^2:
  // 2 sqrt(k I) = 3e-3 N m s/rad), so it swings a few periods and settles.
  double broken_damping_Nms_per_rad = 3e-4;
  // A seized hinge as stick-slip friction (an elasto-plastic "bristle"): a
  // stiff spring whose anchor slides whenever its torque would exceed the
  // breakaway torque. It holds any angle against gravity on the mast (at most
  // 0.015 N m: 3 mrad at 5 N m/rad) and turns, springing back only by
  // 0.3 / 5 = 0.06 rad, under a tip force above 0.3 / 0.15 = 2 N, far below
  // what the screws push with (0.7 x 290 N), so it cannot stall the robot.
  // (A torque-capped motor, Bullet's own friction row, let the mast creep
  // 0.04 rad/s under half the breakaway torque: the solver never quite holds it.)
  double stuck_breakaway_torque_Nm = 0.3;
  double stuck_stiffness_Nm_per_rad = 5.0;  // below the 9.4 N m/rad clamp of the 20 g mast at 1 kHz

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  // (What Bullet's clamps allow depends on the time step: the WhiskerMast checks it.)
  bool IsValid(std::string* why) const;
};

class WhiskerMast {
 public:
  // `T_body_whisker`: the whisker frame (pivot, z = rest mast axis) in the
  // coordinates of `robot_body`'s rigid-body frame. Throws std::invalid_argument
  // for invalid options, or a spring or damping Bullet would clamp at the world's time step.
  WhiskerMast(World& world, btRigidBody* robot_body, const btTransform& T_body_whisker,
              const WhiskerMount& mount, const MastOptions& options, int whisker_index);

  btRigidBody* body() const { return mast_; }
  bool active() const { return active_; }
  // True when an environment object is within the activation margin of the
  // rest pose (a ray along the mast for floors, bounding boxes for obstacles).
  bool CouldTouch(btDiscreteDynamicsWorld& world) const;
  // True when the mast is back at its equilibrium and not moving relative to the chassis.
  bool IsSettled() const;
  void SetActive(World& world, bool active);
  // Mast direction (unit, pivot to tip) in the whisker frame; (0, 0, 1) at rest.
  Eigen::Vector3d MastDirWhisker() const;
  // Deflection angles (a, b) with mast direction u = Rx(a) Ry(b) z: about the
  // whisker x axis, then y.
  Eigen::Vector2d DeflectionRad() const;
  // The (clamp-checked) spring the hinge uses; 0 once broken or stuck.
  double stiffness_Nm_per_rad() const { return stiffness_; }

  // Mechanical faults, from now on (sensor_faults.h): a broken hinge loses its
  // spring and turns freely; a stuck one holds its angle and turns only
  // beyond its breakaway torque, staying where it is left. A faulty mast is
  // always solved (its closed-form rest no longer holds), so the caller must
  // not SetActive(false) it again.
  void Break(World& world);
  void Seize(World& world);
  bool faulty() const { return faulty_; }
  // A stuck hinge's anchor follows the mast wherever the spring torque would
  // pass the breakaway torque; call before every physics step (no-op otherwise).
  void SlideSeizedAnchor();

 private:
  // The axisymmetric hinge spring's torque on the mast and its reaction on
  // the robot, before every physics step (the constructor registers it with
  // the world, which must not step once the mast is gone). No-op with the
  // per-axis springs, at rest, or once faulty (their hinges are Break's and
  // Seize's).
  void ApplySpringTorque();
  // Static equilibrium under gravity in the current chassis attitude, as hinge angles.
  Eigen::Vector2d EquilibriumRad() const;
  btTransform RestMastPose() const;

  btRigidBody* robot_;
  bool active_ = true;
  double length_m_ = 0.0;
  double mass_kg_ = 0.0;
  MastOptions options_;
  btRigidBody* mast_;
  btGeneric6DofSpring2Constraint* hinge_;
  btTransform T_body_whisker_;
  btTransform T_mast_whisker_;
  double stiffness_ = 0.0;
  bool faulty_ = false;
  bool seized_ = false;
  Eigen::Vector2d seized_anchor_rad_ = Eigen::Vector2d::Zero();
};

// Contact flags of all masts from the world's contact manifolds, in one pass.
// `masts[i]->body()` carries user index 2 * i + 1 to be found quickly.
std::array<bool, kNumWhiskers> MastContacts(btDiscreteDynamicsWorld& world,
                                             const std::array<const WhiskerMast*, kNumWhiskers>& masts,
                                             double contact_distance_m);

}  // namespace wb
