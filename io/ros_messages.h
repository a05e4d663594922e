#pragma once

// The ROS 2 message types the bench records, as plain structs with CDR
// (de)serialisation and their ros2msg schema text for MCAP Schema records
// ([mcap-spec: registry.md, ros2 profile]; [ros2-interfaces]; [foxglove-cdr: CdrWriter.ts]).
//
// Field names and order follow the .msg definitions of ros2/common_interfaces
// exactly, since readers decode by the embedded schema text; the structs live
// in wb::ros so that "Pose" or "Imu" cannot collide with the bench's own types.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/cdr.h"

namespace wb::ros {

// builtin_interfaces/Time. Time since the run start here (SimFrame::stamp_ns).
struct Time {
  static constexpr std::string_view kTypeName = "builtin_interfaces/msg/Time";
  int32_t sec = 0;
  uint32_t nanosec = 0;
};
// Splits nanoseconds into sec + nanosec (0 <= nanosec < 1e9). Throws if the
// seconds do not fit the int32 field.
Time TimeFromNanoseconds(int64_t stamp_ns);

struct Header {
  static constexpr std::string_view kTypeName = "std_msgs/msg/Header";
  Time stamp;
  std::string frame_id;
};

struct Point {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Point";
  double x = 0, y = 0, z = 0;
};

struct Vector3 {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Vector3";
  double x = 0, y = 0, z = 0;
};

// Scalar-last, w defaults to 1 as in the .msg file (identity rotation).
struct Quaternion {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Quaternion";
  double x = 0, y = 0, z = 0, w = 1;
};

struct Pose {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Pose";
  Point position;
  Quaternion orientation;
};

struct Twist {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Twist";
  Vector3 linear;
  Vector3 angular;
};

// Covariances are row-major 6x6 over (x, y, z, rot_x, rot_y, rot_z).
struct PoseWithCovariance {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseWithCovariance";
  Pose pose;
  std::array<double, 36> covariance{};
};

struct TwistWithCovariance {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/TwistWithCovariance";
  Twist twist;
  std::array<double, 36> covariance{};
};

struct PoseStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseStamped";
  Header header;
  Pose pose;
};

struct Transform {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Transform";
  Vector3 translation;
  Quaternion rotation;
};

// Pose of child_frame_id in header.frame_id.
struct TransformStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/TransformStamped";
  Header header;
  std::string child_frame_id;
  Transform transform;
};

// Pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  static constexpr std::string_view kTypeName = "nav_msgs/msg/Odometry";
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};

// Covariances row-major 3x3; element 0 = -1 marks "no estimate" (REP-145).
struct Imu {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/Imu";
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};

struct JointState {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/JointState";
  Header header;
  std::vector<std::string> name;
  std::vector<double> position;
  std::vector<double> velocity;
  std::vector<double> effort;
};

struct TFMessage {
  static constexpr std::string_view kTypeName = "tf2_msgs/msg/TFMessage";
  std::vector<TransformStamped> transforms;
};

// Our raw whisker readings: one entry per whisker, in whisker index order.
struct HallReadings {
  static constexpr std::string_view kTypeName = "whiskerbench_msgs/msg/HallReadings";
  Header header;
  float lsb_mt = 0;  // field per LSB [mT]
  std::vector<int16_t> bx_lsb;
  std::vector<int16_t> by_lsb;
  std::vector<int16_t> bz_lsb;
};

// Our simulation ground truth per whisker, in whisker index order.
struct WhiskerTruth {
  static constexpr std::string_view kTypeName = "whiskerbench_msgs/msg/WhiskerTruth";
  Header header;
  std::vector<Point> tip_robot;  // [m] in base_link
  std::vector<float> deflection_x_rad;
  std::vector<float> deflection_y_rad;
  std::vector<bool> in_contact;
};

// The fields of each message in .msg order ([foxglove-cdr: CdrWriter.ts]; [dds-xtypes: 7.6.2.1.2]), listed once for
// both directions: Fields(CdrWriteArchive&, msg) writes them,
// Fields(CdrReadArchive&, msg) reads them (cdr.h).
template <class Archive>
void Fields(Archive& a, Time& m) {
  a.Value(m.sec);
  a.Value(m.nanosec);
}
template <class Archive>
void Fields(Archive& a, Header& m) {
  Fields(a, m.stamp);
  a.Value(m.frame_id);
}
template <class Archive>
void Fields(Archive& a, Point& m) {
  a.Value(m.x);
  a.Value(m.y);
  a.Value(m.z);
}
template <class Archive>
void Fields(Archive& a, Vector3& m) {
  a.Value(m.x);
  a.Value(m.y);
  a.Value(m.z);
}
template <class Archive>
void Fields(Archive& a, Quaternion& m) {
  a.Value(m.x);
  a.Value(m.y);
  a.Value(m.z);
  a.Value(m.w);
}
template <class Archive>
void Fields(Archive& a, Pose& m) {
  Fields(a, m.position);
  Fields(a, m.orientation);
}
template <class Archive>
void Fields(Archive& a, Twist& m) {
  Fields(a, m.linear);
  Fields(a, m.angular);
}
template <class Archive>
void Fields(Archive& a, PoseWithCovariance& m) {
  Fields(a, m.pose);
  a.FixedArray(m.covariance);
}
template <class Archive>
void Fields(Archive& a, TwistWithCovariance& m) {
  Fields(a, m.twist);
  a.FixedArray(m.covariance);
}
template <class Archive>
void Fields(Archive& a, PoseStamped& m) {
  Fields(a, m.header);
  Fields(a, m.pose);
}
template <class Archive>
void Fields(Archive& a, Transform& m) {
  Fields(a, m.translation);
  Fields(a, m.rotation);
}
template <class Archive>
void Fields(Archive& a, TransformStamped& m) {
  Fields(a, m.header);
  a.Value(m.child_frame_id);
  Fields(a, m.transform);
}
template <class Archive>
void Fields(Archive& a, Odometry& m) {
  Fields(a, m.header);
  a.Value(m.child_frame_id);
  Fields(a, m.pose);
  Fields(a, m.twist);
}
template <class Archive>
void Fields(Archive& a, Imu& m) {
  Fields(a, m.header);
  Fields(a, m.orientation);
  a.FixedArray(m.orientation_covariance);
  Fields(a, m.angular_velocity);
  a.FixedArray(m.angular_velocity_covariance);
  Fields(a, m.linear_acceleration);
  a.FixedArray(m.linear_acceleration_covariance);
}
template <class Archive>
void Fields(Archive& a, JointState& m) {
  Fields(a, m.header);
  a.Sequence(m.name);
  a.Sequence(m.position);
  a.Sequence(m.velocity);
  a.Sequence(m.effort);
}
template <class Archive>
void Fields(Archive& a, TFMessage& m) {
  a.Messages(m.transforms, 56);  // a TransformStamped takes at least its 56-byte Transform
}
template <class Archive>
void Fields(Archive& a, HallReadings& m) {
  Fields(a, m.header);
  a.Value(m.lsb_mt);
  a.Sequence(m.bx_lsb);
  a.Sequence(m.by_lsb);
  a.Sequence(m.bz_lsb);
}
template <class Archive>
void Fields(Archive& a, WhiskerTruth& m) {
  Fields(a, m.header);
  a.Messages(m.tip_robot, 24);  // Point = 3 float64
  a.Sequence(m.deflection_x_rad);
  a.Sequence(m.deflection_y_rad);
  a.Sequence(m.in_contact);
}

// A complete CDR message: encapsulation header + payload.
template <typename Msg>
std::vector<uint8_t> SerializeMessage(const Msg& msg) {
  CdrWriter writer;
  CdrWriteArchive archive(writer);
  // Fields() takes the message mutable for the read archive; this one only reads it.
  Fields(archive, const_cast<Msg&>(msg));
  return writer.TakeBytes();
}

template <typename Msg>
Msg DeserializeMessage(const uint8_t* data, size_t size) {
  CdrReader reader(data, size);
  CdrReadArchive archive(reader);
  Msg msg;
  Fields(archive, msg);
  return msg;
}
template <typename Msg>
Msg DeserializeMessage(const std::vector<uint8_t>& data) {
  return DeserializeMessage<Msg>(data.data(), data.size());
}

// The MCAP "ros2msg" schema data for a type name such as
// "nav_msgs/msg/Odometry": the type's .msg text, then for every dependency
// (depth-first, each once) a line of 80 '=', "MSG: pkg/Type" and its .msg
// text [mcap-spec: registry.md, ros2 profile]. Throws for a type not listed in this header.
std::string Ros2MsgSchema(std::string_view type_name);

}  // namespace wb::ros
