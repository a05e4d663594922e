#pragma once

// Bullet <-> Eigen conversions (Bullet is built in double precision here).

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

namespace wb {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

inline btTransform ToBt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(Eigen::Vector3d(T.translation())));
}

inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline Eigen::Matrix3d ToEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

inline Eigen::Isometry3d ToEigen(const btTransform& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(T.getBasis());
  out.translation() = ToEigen(T.getOrigin());
  return out;
}

}  // namespace wb
