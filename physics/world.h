#pragma once

// A deterministic Bullet world: built fresh for every run, stepped with a fixed
// time step and an integer tick counter.
//
// Rules (docs/architecture.md; [bullet3: issue #2442, PR #3099]): stepSimulation(dt, 0) once per
// tick; m_deterministicOverlappingPairs on; no solver order randomisation; the
// single-threaded btDiscreteDynamicsWorld; no deactivation. A new World is a new
// set of Bullet objects: never reuse one across runs (manifolds and warm-start
// impulses carry history).

#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

namespace wb {

// Collision groups: masts touch only the environment, never each other or the chassis.
enum CollisionGroup : int {
  kGroupEnvironment = 1 << 0,
  kGroupRobot = 1 << 1,
  kGroupWhisker = 1 << 2,
};

struct WorldOptions {
  // 1 kHz keeps the whisker springs below Bullet's silent stiffness clamp
  // (omega_n * dt <= 0.25, [bullet3: btGeneric6DofSpring2Constraint.cpp]) with the mast inertia chosen in
  // simulator/whisker_mast.h.
  double dt_s = 1e-3;
  // PGS iterations; 10 is Bullet's default, enough for one chassis and 64 masts
  // (pybullet uses 50, [bullet3: PhysicsServerCommandProcessor.cpp]).
  int solver_iterations = 10;
  double gravity_mps2 = 9.81;
  // A body faster than this is treated as exploded (the robot moves at 0.2 m/s).
  double max_linear_speed_mps = 50.0;
  double max_angular_speed_radps = 500.0;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Thrown when the simulation becomes numerically invalid; names tick and body.
class PhysicsDivergedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class World {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit World(const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  btDiscreteDynamicsWorld& bullet();
  const WorldOptions& options() const { return options_; }
  int64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * options_.dt_s; }

  // Adds a body that the World owns, under a name used in error messages.
  // `mass_kg` = 0 makes a static body. The shape must outlive the world: pass it
  // through AdoptShape.
  btRigidBody* AddBody(const std::string& name, btCollisionShape* shape, double mass_kg,
                       const btTransform& T_world_body, int group, int mask,
                       const btVector3& inertia_override = btVector3(0, 0, 0));
  // The World keeps the shape alive for its own lifetime.
  template <class Shape>
  Shape* AdoptShape(std::unique_ptr<Shape> shape) {
    Shape* raw = shape.get();
    shapes_.push_back(std::move(shape));
    return raw;
  }
  // Keeps data that Bullet references without copying (heightfield samples).
  void KeepAlive(std::shared_ptr<const void> data) { kept_data_.push_back(std::move(data)); }
  void AddConstraint(std::unique_ptr<btTypedConstraint> constraint, bool disable_collisions_between_linked);

  // Called after collision detection and before the solver in every step; the
  // place to rewrite contact points (screw traction, simulator/rm3_robot.cc).
  using PreSolveHook = std::function<void(btDiscreteDynamicsWorld&, double dt_s)>;
  void AddPreSolveHook(PreSolveHook hook);

  // Called at the start of every step, before Bullet integrates the applied
  // forces: the place for forces and torques that act like gravity (an
  // impulse given in a pre-solve hook instead meets the solver half-way, and
  // a whisker spring applied so settled 8 % off its static angle).
  using PreStepHook = std::function<void()>;
  void AddPreStepHook(PreStepHook hook) { pre_step_hooks_.push_back(std::move(hook)); }

  // Takes a body (with the constraints attached to it) out of the simulation
  // and puts it back, keeping its collision group and mask. Used to let whisker
  // masts that cannot touch anything rest with the chassis (whisker_mast.h).
  void SetBodyEnabled(btRigidBody* body, bool enabled);
  void SetConstraintEnabled(btTypedConstraint* constraint, bool enabled);

  // One fixed step. Throws PhysicsDivergedError naming tick and body when a
  // body's transform or velocity is not finite or exceeds the speed limits.
  void Step();

  const std::string& NameOf(const btCollisionObject* object) const;

 private:
  class HookedWorld;
  void CheckBodies() const;

  WorldOptions options_;
  int64_t tick_ = 0;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<HookedWorld> dynamics_world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMotionState>> motion_states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::string> body_names_;
  std::vector<std::pair<int, int>> body_group_mask_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::vector<bool> constraint_disables_collisions_;
  std::vector<std::shared_ptr<const void>> kept_data_;
  std::vector<PreStepHook> pre_step_hooks_;
};

}  // namespace wb
