#pragma once

// One whisker mast as a Bullet body on a spring hinge: two bending axes with
// springs and hard stops, twist and translation locked
// (shared/reference/whisker.md section 6, physics.md section 7).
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

#include "physics/world.h"
#include "whisker_model/whisker_layout.h"

namespace wb {

struct MastOptions {
  // Mast radius (RM3_gazebo whisker_snippets.xacro: cylinder r = 2 mm).
  double radius_m = 0.002;
  // Mast mass. A 2 mm polyamide mast weighs about 2 g (whisker.md section 6); we
  // inflate it tenfold ("armature", as MuJoCo models do) so that the 5.7 N m/rad
  // spring stays below Bullet's silent stiffness clamp at 1 kHz:
  // K <= I/(16 dt^2) needs I >= 9.1e-5 kg m^2; 20 g gives I_pivot = 1.5e-4
  // (physics.md section 7.2). Static deflection does not depend on it.
  double mass_kg = 0.020;
  // Spring of each bending axis. RM3_gazebo sets 5.7 N m/rad, but its robot is
  // kinematic (planar_move): mast forces never act back on it. On our dynamic
  // robot a 5.7 N m/rad mast lifted 45 deg over a box edge pushes back with
  // about 25 N; with the 8-10 masts a box engages, that exceeds the screws'
  // traction (0.6 x 290 N) and the robot stalls. Measured on the circle track
  // (docs/whiskers.md): it strays 0.6 m or stalls from 2.0 N m/rad up, follows
  // within 6 cm at 1.5 and 3 cm at 1.0. 1.0 leaves margin, and a 5 N tip force
  // at 45 deg is still a firm silicone hinge.
  double stiffness_Nm_per_rad = 1.0;
  // Damping as a ratio of critical. RM3_gazebo's 2.0 N m s/rad is far above the
  // clamp I/dt = 0.15 (whisker.md section 6): we damp critically, so a released
  // mast settles within a few periods (31 Hz natural frequency) without ringing.
  double damping_ratio = 1.0;
  // Hard stops of the silicone housing; RM3_gazebo's limits are +-pi/2, the
  // housing stops a real mast earlier.
  double max_deflection_rad = 1.3;
  // Contact friction of the mast (RM3_gazebo mu = 0): a frictionless tip slides
  // over obstacles instead of jamming as a strut (physics.md section 7.3).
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
};

class WhiskerMast {
 public:
  // `T_body_whisker`: the whisker frame (pivot, z = rest mast axis) in the
  // coordinates of `robot_body`'s rigid-body frame.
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
  // The (clamp-checked) spring the hinge uses.
  double stiffness_Nm_per_rad() const { return stiffness_; }

 private:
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
};

// Contact flags of all masts from the world's contact manifolds, in one pass.
// `masts[i]->body()` carries user index 2 * i + 1 to be found quickly.
std::array<bool, kNumWhiskers> MastContacts(btDiscreteDynamicsWorld& world,
                                             const std::array<const WhiskerMast*, kNumWhiskers>& masts,
                                             double contact_distance_m);

}  // namespace wb
