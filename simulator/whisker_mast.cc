#include "simulator/whisker_mast.h"

#include "physics/conversions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/fields.h"
#include "common/option_rules.h"

namespace wb {

bool MastOptions::IsValid(std::string* why) const {
  return RequirePositive(radius_m, "radius_m", why) &&
         RequirePositive(mass_kg, "mass_kg", why) &&
         // The rest pose under gravity divides by it (EquilibriumRad).
         RequirePositive(stiffness_Nm_per_rad, "stiffness_Nm_per_rad", why) &&
         RequireNotNegative(damping_ratio, "damping_ratio", why) &&
         RequireIn(max_deflection_rad, 0.0, 0.5 * M_PI, "(0, pi/2]", "max_deflection_rad", why) &&
         RequireNotNegative(friction, "friction", why) &&
         RequireNotNegative(contact_distance_m, "contact_distance_m", why) &&
         RequireNotNegative(activation_margin_m, "activation_margin_m", why) &&
         RequireNotNegative(settled_deflection_rad, "settled_deflection_rad", why) &&
         RequireNotNegative(settled_rate_radps, "settled_rate_radps", why) &&
         RequireNotNegative(broken_damping_Nms_per_rad, "broken_damping_Nms_per_rad", why) &&
         RequirePositive(stuck_breakaway_torque_Nm, "stuck_breakaway_torque_Nm", why) &&
         RequirePositive(stuck_stiffness_Nm_per_rad, "stuck_stiffness_Nm_per_rad", why);
}

WhiskerMast::WhiskerMast(World& world, btRigidBody* robot_body, const btTransform& T_body_whisker,
                         const WhiskerMount& mount, const MastOptions& options, int whisker_index)
    : robot_(robot_body),
      length_m_(mount.mast_length_m),
      mass_kg_(options.mass_kg),
      options_(options),
      T_body_whisker_(T_body_whisker) {
  ThrowUnlessValid(__func__, options);
  const double L = mount.mast_length_m;
  const double r = options.radius_m;
  // Capsule from the pivot to the tip; the body frame sits at its centre.
  auto* shape = world.AdoptShape(std::make_unique<btCapsuleShapeZ>(r, L - 2.0 * r));
  const double m = options.mass_kg;
  const double I_centre = m * L * L / 12.0;
  // The axial inertia of a 2 mm rod (m r^2 / 2) would make the locked twist row
  // 4000x stiffer than the bending rows; a tenth of the bending inertia keeps
  // the solver well conditioned and does not move: twist is locked.
  const btVector3 inertia(I_centre, I_centre, 0.1 * I_centre);
  const double pivot_inertia = I_centre + m * (L / 2.0) * (L / 2.0);

  T_mast_whisker_ = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -L / 2.0));
  const btTransform T_world_body = robot_body->getWorldTransform();
  const btTransform T_world_mast = T_world_body * T_body_whisker * T_mast_whisker_.inverse();
  mast_ = world.AddBody("whisker_" + std::to_string(whisker_index), shape, m, T_world_mast, kGroupWhisker,
                        kGroupEnvironment, inertia);
  mast_->setFriction(options.friction);
  mast_->setUserIndex2(2 * whisker_index + 1);
  // CCD: the mast is thinner than the distance the robot covers in a few steps.
  mast_->setCcdMotionThreshold(static_cast<btScalar>(r));
  mast_->setCcdSweptSphereRadius(static_cast<btScalar>(r));

  const double dt = world.options().dt_s;
  // Bullet clamps a Spring2 spring to I/(16 dt^2) and the damping to I/dt
  // without telling [bullet3: btGeneric6DofSpring2Constraint.cpp]: refuse parameters it would
  // silently change. (The axisymmetric spring is applied explicitly; the same
  // bound, sqrt(k / I) dt <= 1/4, keeps its integration accurate.)
  const double k_max = pivot_inertia / (16.0 * dt * dt);
  if (options.stiffness_Nm_per_rad > k_max) {
    throw std::invalid_argument("whisker spring " + std::to_string(options.stiffness_Nm_per_rad) +
                                " N m/rad exceeds Bullet's stable limit " + std::to_string(k_max) +
                                " N m/rad for dt = " + std::to_string(dt) +
                                " s; raise the mast inertia or lower the time step");
  }
  stiffness_ = options.stiffness_Nm_per_rad;
  const double damping = 2.0 * options.damping_ratio * std::sqrt(stiffness_ * pivot_inertia);
  if (damping > pivot_inertia / dt) {
    throw std::invalid_argument("whisker damping " + std::to_string(damping) + " N m s/rad exceeds Bullet's limit " +
                                std::to_string(pivot_inertia / dt));
  }

  auto hinge = std::make_unique<btGeneric6DofSpring2Constraint>(*robot_body, *mast_, T_body_whisker,
                                                                 T_mast_whisker_, RO_XYZ);
  hinge->setLinearLowerLimit(btVector3(0, 0, 0));
  hinge->setLinearUpperLimit(btVector3(0, 0, 0));
  const btScalar lim = static_cast<btScalar>(options.max_deflection_rad);
  hinge->setAngularLowerLimit(btVector3(-lim, -lim, 0));
  hinge->setAngularUpperLimit(btVector3(lim, lim, 0));
  for (int axis = 3; axis <= 4; ++axis) {
    hinge->enableSpring(axis, true);
    // With the axisymmetric hinge the spring is ApplySpringTorque's.
    hinge->setStiffness(axis, options.axisymmetric_hinge ? 0 : static_cast<btScalar>(stiffness_), false);
    hinge->setDamping(axis, static_cast<btScalar>(damping), false);
    hinge->setEquilibriumPoint(axis, 0);
  }
  hinge_ = hinge.get();
  world.AddConstraint(std::move(hinge), true);
  if (options.axisymmetric_hinge) world.AddPreStepHook([this] { ApplySpringTorque(); });
  // Start resting; the first activity check wakes the masts that can touch something.
  SetActive(world, false);
}

namespace {

// Deflection angles (a, b) to the relative rotation Rx(a) * Ry(b) of the mast.
btMatrix3x3 HingeRotation(const Eigen::Vector2d& angles_rad) {
  return btMatrix3x3(btQuaternion(btVector3(1, 0, 0), angles_rad.x())) *
         btMatrix3x3(btQuaternion(btVector3(0, 1, 0), angles_rad.y()));
}

}  // namespace

Eigen::Vector2d WhiskerMast::EquilibriumRad() const {
  const btMatrix3x3 R_world_whisker = robot_->getWorldTransform().getBasis() * T_body_whisker_.getBasis();
  // The mast keeps the gravity the world gave it even while resting (static bases have none).
  const btVector3 gravity_whisker = R_world_whisker.transpose() * mast_->getGravity();
  Eigen::Vector2d angles(0, 0);
  // K theta = (L/2) u(theta) x m g: a contraction (gravity stiffness m g L/2 =
  // 0.015 N m/rad against K = 0.5), three iterations reach 1e-6 rad.
  for (int iteration = 0; iteration < 3; ++iteration) {
    const btVector3 u = HingeRotation(angles).getColumn(2);
    const btVector3 torque = (0.5 * length_m_ * u).cross(mass_kg_ * gravity_whisker);
    angles = Eigen::Vector2d(torque.x(), torque.y()) / stiffness_;
  }
  return angles;
}

btTransform WhiskerMast::RestMastPose() const {
  const btTransform T_world_pivot = robot_->getWorldTransform() * T_body_whisker_;
  return T_world_pivot * btTransform(HingeRotation(EquilibriumRad())) * T_mast_whisker_.inverse();
}

bool WhiskerMast::CouldTouch(btDiscreteDynamicsWorld& world) const {
  const btTransform T_world_pivot = robot_->getWorldTransform() * T_body_whisker_;
  const btVector3 pivot = T_world_pivot.getOrigin();
  const btVector3 beyond_tip = T_world_pivot * btVector3(0, 0, length_m_ + options_.activation_margin_m);
  btCollisionWorld::ClosestRayResultCallback ray(pivot, beyond_tip);
  ray.m_collisionFilterGroup = kGroupWhisker;
  ray.m_collisionFilterMask = kGroupEnvironment;
  world.rayTest(pivot, beyond_tip, ray);
  if (ray.hasHit()) return true;

  // Obstacles: the rest capsule's box, grown by the margin. Floors (planes and
  // heightfields have unbounded boxes) are the ray's job.
  struct Overlap : btBroadphaseAabbCallback {
    bool found = false;
    bool process(const btBroadphaseProxy* proxy) override {
      const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      const int type = object->getCollisionShape()->getShapeType();
      if ((proxy->m_collisionFilterGroup & kGroupEnvironment) && type != STATIC_PLANE_PROXYTYPE &&
          type != TERRAIN_SHAPE_PROXYTYPE) {
        found = true;
        return false;
      }
      return true;
    }
  } overlap;
  btVector3 lo, hi;
  mast_->getCollisionShape()->getAabb(RestMastPose(), lo, hi);
  const btVector3 margin(options_.activation_margin_m, options_.activation_margin_m, options_.activation_margin_m);
  world.getBroadphase()->aabbTest(lo - margin, hi + margin, overlap);
  return overlap.found;
}

void WhiskerMast::Break(World& world) {
  SetActive(world, true);
  for (int axis = 3; axis <= 4; ++axis) {
    hinge_->setStiffness(axis, 0, false);
    hinge_->setDamping(axis, static_cast<btScalar>(options_.broken_damping_Nms_per_rad), false);
  }
  stiffness_ = 0.0;
  faulty_ = true;
}

void WhiskerMast::Seize(World& world) {
  SetActive(world, true);
  const double pivot_inertia = mass_kg_ * length_m_ * length_m_ / 3.0;
  const double k = options_.stuck_stiffness_Nm_per_rad;
  hinge_->calculateTransforms();
  for (int i = 0; i < 2; ++i) {
    seized_anchor_rad_[i] = hinge_->getAngle(i);
    hinge_->setStiffness(3 + i, static_cast<btScalar>(k), false);
    hinge_->setDamping(3 + i, static_cast<btScalar>(2.0 * std::sqrt(k * pivot_inertia)), false);
    hinge_->setEquilibriumPoint(3 + i, static_cast<btScalar>(seized_anchor_rad_[i]));
  }
  stiffness_ = 0.0;
  faulty_ = true;
  seized_ = true;
}

void WhiskerMast::ApplySpringTorque() {
  if (!options_.axisymmetric_hinge || !active_ || faulty_) return;
  const btVector3 rest_axis = (robot_->getWorldTransform() * T_body_whisker_).getBasis().getColumn(2);
  const btVector3 mast_axis = (mast_->getWorldTransform() * T_mast_whisker_).getBasis().getColumn(2);
  const btVector3 tilt_axis = rest_axis.cross(mast_axis);  // length sin theta
  const btScalar sin_theta = tilt_axis.length();
  if (sin_theta < btScalar(1e-12)) return;
  const btScalar theta = std::atan2(sin_theta, rest_axis.dot(mast_axis));
  const btVector3 torque = tilt_axis * (-static_cast<btScalar>(stiffness_) * theta / sin_theta);
  mast_->applyTorque(torque);
  robot_->applyTorque(-torque);
}

void WhiskerMast::SlideSeizedAnchor() {
  if (!seized_) return;
  const double max_stretch_rad = options_.stuck_breakaway_torque_Nm / options_.stuck_stiffness_Nm_per_rad;
  hinge_->calculateTransforms();
  for (int i = 0; i < 2; ++i) {
    const double angle_rad = hinge_->getAngle(i);
    const double stretch_rad = std::clamp(angle_rad - seized_anchor_rad_[i], -max_stretch_rad, max_stretch_rad);
    if (angle_rad - stretch_rad == seized_anchor_rad_[i]) continue;
    seized_anchor_rad_[i] = angle_rad - stretch_rad;
    hinge_->setEquilibriumPoint(3 + i, static_cast<btScalar>(seized_anchor_rad_[i]));
  }
}

bool WhiskerMast::IsSettled() const {
  if (!active_) return true;
  if (faulty_) return false;
  const Eigen::Vector2d offset = DeflectionRad() - EquilibriumRad();
  const btVector3 relative_rate = mast_->getAngularVelocity() - robot_->getAngularVelocity();
  return offset.norm() < options_.settled_deflection_rad && relative_rate.length() < options_.settled_rate_radps;
}

void WhiskerMast::SetActive(World& world, bool active) {
  if (active == active_) return;
  if (active) {
    const btTransform T_world_mast = RestMastPose();
    mast_->setWorldTransform(T_world_mast);
    mast_->setInterpolationWorldTransform(T_world_mast);
    mast_->setLinearVelocity(robot_->getVelocityInLocalPoint(T_world_mast.getOrigin() - robot_->getCenterOfMassPosition()));
    mast_->setAngularVelocity(robot_->getAngularVelocity());
    mast_->clearForces();
    world.SetBodyEnabled(mast_, true);
    world.SetConstraintEnabled(hinge_, true);
  } else {
    world.SetConstraintEnabled(hinge_, false);
    world.SetBodyEnabled(mast_, false);
  }
  active_ = active;
}

Eigen::Vector3d WhiskerMast::MastDirWhisker() const {
  if (!active_) {
    const btVector3 u = HingeRotation(EquilibriumRad()).getColumn(2);
    return Eigen::Vector3d(u.x(), u.y(), u.z());
  }
  const btTransform T_world_pivot_robot = robot_->getWorldTransform() * T_body_whisker_;
  const btTransform T_world_pivot_mast = mast_->getWorldTransform() * T_mast_whisker_;
  const btMatrix3x3 R_rel = T_world_pivot_robot.getBasis().transposeTimes(T_world_pivot_mast.getBasis());
  return ToEigen(R_rel).col(2).normalized();
}

Eigen::Vector2d WhiskerMast::DeflectionRad() const {
  // Angles (a, b) of u = Rx(a) Ry(b) z = (sin b, -sin a cos b, cos a cos b),
  // the same convention as HingeRotation, for active and resting masts alike.
  const Eigen::Vector3d u = MastDirWhisker();
  return Eigen::Vector2d(std::atan2(-u.y(), u.z()), std::asin(std::clamp(u.x(), -1.0, 1.0)));
}

std::array<bool, kNumWhiskers> MastContacts(btDiscreteDynamicsWorld& world,
                                             const std::array<const WhiskerMast*, kNumWhiskers>& masts,
                                             double contact_distance_m) {
  std::array<bool, kNumWhiskers> contact{};
  btDispatcher* dispatcher = world.getDispatcher();
  const int num_manifolds = dispatcher->getNumManifolds();
  for (int i = 0; i < num_manifolds; ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    for (const btCollisionObject* object : {manifold->getBody0(), manifold->getBody1()}) {
      const int tag = object->getUserIndex2();
      if (tag <= 0 || (tag % 2) == 0) continue;
      const int whisker = (tag - 1) / 2;
      if (whisker >= kNumWhiskers || masts[static_cast<size_t>(whisker)]->body() != object) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        if (manifold->getContactPoint(p).getDistance() < contact_distance_m) {
          contact[static_cast<size_t>(whisker)] = true;
          break;
        }
      }
    }
  }
  return contact;
}

}  // namespace wb
