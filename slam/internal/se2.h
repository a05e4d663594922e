#pragma once

// Planar rigid transforms for the estimators: the RM3 drives on a floor, so the
// SLAM state is SE(2) (x, y, yaw) while the interface speaks Isometry3d.

#include <Eigen/Geometry>
#include <cmath>

namespace wb {

// Wraps an angle to [-pi, pi).
inline double NormalizeAngle(double angle_rad) {
  return angle_rad - 2.0 * M_PI * std::floor((angle_rad + M_PI) / (2.0 * M_PI));
}

// X_ab: the pose of frame b in frame a.
struct Se2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Eigen::Vector2d translation() const { return {x_m, y_m}; }
  Eigen::Matrix2d rotation() const { return Eigen::Rotation2Dd(yaw_rad).toRotationMatrix(); }
  Se2 operator*(const Se2& b) const {
    const Eigen::Vector2d t = translation() + rotation() * b.translation();
    return {t.x(), t.y(), NormalizeAngle(yaw_rad + b.yaw_rad)};
  }
  Se2 inverse() const {
    const Eigen::Vector2d t = -(rotation().transpose() * translation());
    return {t.x(), t.y(), NormalizeAngle(-yaw_rad)};
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d q = translation() + rotation() * p.head<2>();
    return {q.x(), q.y(), p.z()};
  }
};

// The planar part of a 3-D pose: translation x, y and the heading of its x axis.
inline Se2 ProjectToSe2(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x_axis = T.linear().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

// A planar transform as a 3-D one: rotation about z, translation in x-y.
inline Eigen::Isometry3d LiftToIsometry3d(const Se2& X) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(X.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(X.x_m, X.y_m, 0.0);
  return T;
}

// (1 - s) a + s b on the translation and along the shorter arc on the yaw.
inline Se2 Interpolate(const Se2& a, const Se2& b, double s) {
  return {a.x_m + s * (b.x_m - a.x_m), a.y_m + s * (b.y_m - a.y_m),
          NormalizeAngle(a.yaw_rad + s * NormalizeAngle(b.yaw_rad - a.yaw_rad))};
}

}  // namespace wb
