#include "io/internal/frame_messages.h"

#include <array>

namespace wb::internal {
namespace {

// RM3 covariances of the kinematic velocity estimate [rm3-ros: messages_preparer_for_filtering.py].
constexpr double kOdomVxVariance = 0.025;  // (m/s)^2
constexpr double kOdomVyVariance = 0.005;  // (m/s)^2
constexpr double kOdomWzVariance = 0.05;   // (rad/s)^2
// Variance for the dimensions planar odometry does not observe (z, roll,
// pitch): large, as ROS planar odometry drivers do, so filters ignore them.
constexpr double kNotObservedVariance = 1e6;

// 6x6 row-major covariance with the given diagonal.
std::array<double, 36> DiagonalCovariance6(const std::array<double, 6>& diagonal) {
  std::array<double, 36> covariance{};
  for (int i = 0; i < 6; ++i) covariance[i * 7] = diagonal[i];
  return covariance;
}

}  // namespace

ros::Vector3 ToVector3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
ros::Point ToPoint(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

ros::Quaternion ToQuaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {q.x(), q.y(), q.z(), q.w()};
}

ros::Pose ToPose(const Eigen::Isometry3d& T) { return {ToPoint(T.translation()), ToQuaternion(T.linear())}; }

ros::TransformStamped ToTransformStamped(const ros::Header& header, const std::string& child,
                                         const Eigen::Isometry3d& T_parent_child) {
  ros::TransformStamped t;
  t.header = header;
  t.child_frame_id = child;
  t.transform.translation = ToVector3(T_parent_child.translation());
  t.transform.rotation = ToQuaternion(T_parent_child.linear());
  return t;
}

// Pose covariance is not modelled (0) except the unobserved z/roll/pitch; twist has the RM3
// kinematic variances [rm3-ros: messages_preparer_for_filtering.py].
ros::Odometry WheelOdometry(const SimFrame& frame, const ros::Time& stamp) {
  ros::Odometry odom;
  odom.header = {stamp, "odom"};
  odom.child_frame_id = "base_link";
  odom.pose.pose = ToPose(frame.T_odom_robot);
  odom.pose.covariance =
      DiagonalCovariance6({0, 0, kNotObservedVariance, kNotObservedVariance, kNotObservedVariance, 0});
  odom.twist.twist = {ToVector3(frame.odom_v_robot_mps), ToVector3(frame.odom_w_robot_radps)};
  odom.twist.covariance = DiagonalCovariance6({kOdomVxVariance, kOdomVyVariance, kNotObservedVariance,
                                               kNotObservedVariance, kNotObservedVariance, kOdomWzVariance});
  return odom;
}

}  // namespace wb::internal
