#include "physics/world.h"

#include <cmath>
#include <sstream>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {

bool WorldOptions::IsValid(std::string* why) const {
  return RequirePositive(dt_s, "dt_s", why) &&
         RequireAtLeast(solver_iterations, 1, "solver_iterations", why) &&
         RequireNotNegative(gravity_mps2, "gravity_mps2", why) &&
         RequirePositive(max_linear_speed_mps, "max_linear_speed_mps", why) &&
         RequirePositive(max_angular_speed_radps, "max_angular_speed_radps", why);
}

// btDiscreteDynamicsWorld::solveConstraints runs after collision detection, so
// overriding it is the robust place to edit contact points every step
// ([bullet3: btManifoldResult.h, btDiscreteDynamicsWorld.h]: gContactAddedCallback misses cached points).
class World::HookedWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  std::vector<PreSolveHook> hooks;
  double dt_s = 0.0;

 protected:
  void solveConstraints(btContactSolverInfo& solver_info) override {
    for (const PreSolveHook& hook : hooks) hook(*this, dt_s);
    btDiscreteDynamicsWorld::solveConstraints(solver_info);
  }
};

World::World(const WorldOptions& options) : options_(options) {
  ThrowUnlessValid("World", options_);
  collision_configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  solver_->reset();  // resets the solver's own random seed [bullet3: btSequentialImpulseConstraintSolver.cpp]
  dynamics_world_ = std::make_unique<HookedWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                  collision_configuration_.get());
  dynamics_world_->dt_s = options_.dt_s;
  dynamics_world_->setGravity(btVector3(0, 0, -options_.gravity_mps2));
  dynamics_world_->getDispatchInfo().m_deterministicOverlappingPairs = true;
  btContactSolverInfo& info = dynamics_world_->getSolverInfo();
  info.m_numIterations = options_.solver_iterations;
  // Warm starting on, order randomisation off (SOLVER_SIMD is a no-op on Linux).
  info.m_solverMode = SOLVER_USE_WARMSTARTING;
}

World::~World() {
  // Bullet does not own what we added: remove in reverse order before freeing.
  for (auto it = constraints_.rbegin(); it != constraints_.rend(); ++it) {
    dynamics_world_->removeConstraint(it->get());
  }
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) {
    if ((*it)->isInWorld()) dynamics_world_->removeRigidBody(it->get());
  }
}

btRigidBody* World::AddBody(const std::string& name, btCollisionShape* shape, double mass_kg,
                            const btTransform& T_world_body, int group, int mask,
                            const btVector3& inertia_override) {
  btVector3 inertia(0, 0, 0);
  if (mass_kg > 0.0) {
    if (inertia_override.isZero()) {
      shape->calculateLocalInertia(mass_kg, inertia);
    } else {
      inertia = inertia_override;
    }
  }
  motion_states_.push_back(std::make_unique<btDefaultMotionState>(T_world_body));
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, motion_states_.back().get(), shape, inertia);
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody* body = bodies_.back().get();
  body->setActivationState(DISABLE_DEACTIVATION);  // a 0.2 m/s robot would fall asleep otherwise
  body->setUserIndex(static_cast<int>(body_names_.size()));
  body_names_.push_back(name);
  body_group_mask_.emplace_back(group, mask);
  dynamics_world_->addRigidBody(body, group, mask);
  return body;
}

void World::AddConstraint(std::unique_ptr<btTypedConstraint> constraint, bool disable_collisions_between_linked) {
  dynamics_world_->addConstraint(constraint.get(), disable_collisions_between_linked);
  constraint->setUserConstraintId(static_cast<int>(constraints_.size()));
  constraints_.push_back(std::move(constraint));
  constraint_disables_collisions_.push_back(disable_collisions_between_linked);
}

void World::SetBodyEnabled(btRigidBody* body, bool enabled) {
  if (body->isInWorld() == enabled) return;
  if (enabled) {
    const auto [group, mask] = body_group_mask_[static_cast<size_t>(body->getUserIndex())];
    dynamics_world_->addRigidBody(body, group, mask);
  } else {
    dynamics_world_->removeRigidBody(body);
  }
}

void World::SetConstraintEnabled(btTypedConstraint* constraint, bool enabled) {
  const size_t id = static_cast<size_t>(constraint->getUserConstraintId());
  if (enabled) {
    dynamics_world_->addConstraint(constraint, constraint_disables_collisions_[id]);
  } else {
    dynamics_world_->removeConstraint(constraint);
  }
}

btDiscreteDynamicsWorld& World::bullet() { return *dynamics_world_; }

void World::AddPreSolveHook(PreSolveHook hook) { dynamics_world_->hooks.push_back(std::move(hook)); }

void World::Step() {
  for (const PreStepHook& hook : pre_step_hooks_) hook();
  dynamics_world_->stepSimulation(static_cast<btScalar>(options_.dt_s), 0);
  ++tick_;
  CheckBodies();
}

const std::string& World::NameOf(const btCollisionObject* object) const {
  static const std::string unknown = "<unknown body>";
  const int index = object->getUserIndex();
  if (index < 0 || index >= static_cast<int>(body_names_.size())) return unknown;
  return body_names_[static_cast<size_t>(index)];
}

namespace {
bool IsFinite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
}  // namespace

void World::CheckBodies() const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const btRigidBody& body = *bodies_[i];
    if (body.isStaticObject() || !body.isInWorld()) continue;
    const btVector3& p = body.getWorldTransform().getOrigin();
    const btVector3& v = body.getLinearVelocity();
    const btVector3& w = body.getAngularVelocity();
    const char* problem = nullptr;
    if (!IsFinite(p) || !IsFinite(v) || !IsFinite(w)) {
      problem = "a non-finite position or velocity (NaN or inf)";
    } else if (v.length() > options_.max_linear_speed_mps) {
      problem = "an exploding linear speed";
    } else if (w.length() > options_.max_angular_speed_radps) {
      problem = "an exploding angular speed";
    }
    if (problem != nullptr) {
      std::ostringstream message;
      message << "physics diverged at tick " << tick_ << " (t = " << time_s() << " s): body '" << body_names_[i]
              << "' has " << problem << ": position (" << p.x() << ", " << p.y() << ", " << p.z()
              << ") m, speed " << v.length() << " m/s, " << w.length() << " rad/s (limits "
              << options_.max_linear_speed_mps << " m/s, " << options_.max_angular_speed_radps << " rad/s)";
      throw PhysicsDivergedError(message.str());
    }
  }
}

}  // namespace wb
