#pragma once

// The messages DatasetWriter and the contact export (contacts_writer.h) both
// write, built alike so that the export's /odom and /tf are the dataset's
// (docs/dataset.md): conversions of poses and the robot's own odometry.

#include <Eigen/Geometry>
#include <string>

#include "io/ros_messages.h"
#include "robot_model/sim_frame.h"

namespace wb::internal {

// QoS as rosbag2 stores it [rosbag2: metadata_io.cpp, test resources]: "" = default; /tf_static is
// latched (durability 1 = transient_local) so late subscribers get it.
inline constexpr const char* kTransientLocalQos =
    "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 1\n  deadline:\n    sec: 0\n"
    "    nsec: 0\n  lifespan:\n    sec: 0\n    nsec: 0\n  liveliness: 1\n"
    "  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n"
    "  avoid_ros_namespace_conventions: false";

ros::Vector3 ToVector3(const Eigen::Vector3d& v);
ros::Point ToPoint(const Eigen::Vector3d& p);
// Normalised, with w >= 0 (q and -q are the same rotation), so equal poses print equally.
ros::Quaternion ToQuaternion(const Eigen::Matrix3d& R);
ros::Pose ToPose(const Eigen::Isometry3d& T);
ros::TransformStamped ToTransformStamped(const ros::Header& header, const std::string& child,
                                         const Eigen::Isometry3d& T_parent_child);

// /odom: the robot's own odometry, odom -> base_link, with the RM3 covariances (docs/dataset.md).
ros::Odometry WheelOdometry(const SimFrame& frame, const ros::Time& stamp);

}  // namespace wb::internal
