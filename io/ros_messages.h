#pragma once

// The ROS 2 message types the bench records, as plain structs with CDR
// (de)serialisation and their ros2msg schema text for MCAP Schema records
// (shared/reference/formats.md sections 4 and 8).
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

// CDR payload writers/readers, fields in .msg order (formats.md 8).
void Serialize(CdrWriter& writer, const Time& msg);
void Serialize(CdrWriter& writer, const Header& msg);
void Serialize(CdrWriter& writer, const Point& msg);
void Serialize(CdrWriter& writer, const Vector3& msg);
void Serialize(CdrWriter& writer, const Quaternion& msg);
void Serialize(CdrWriter& writer, const Pose& msg);
void Serialize(CdrWriter& writer, const Twist& msg);
void Serialize(CdrWriter& writer, const PoseWithCovariance& msg);
void Serialize(CdrWriter& writer, const TwistWithCovariance& msg);
void Serialize(CdrWriter& writer, const PoseStamped& msg);
void Serialize(CdrWriter& writer, const Transform& msg);
void Serialize(CdrWriter& writer, const TransformStamped& msg);
void Serialize(CdrWriter& writer, const Odometry& msg);
void Serialize(CdrWriter& writer, const Imu& msg);
void Serialize(CdrWriter& writer, const JointState& msg);
void Serialize(CdrWriter& writer, const TFMessage& msg);
void Serialize(CdrWriter& writer, const HallReadings& msg);
void Serialize(CdrWriter& writer, const WhiskerTruth& msg);

void Deserialize(CdrReader& reader, Time& msg);
void Deserialize(CdrReader& reader, Header& msg);
void Deserialize(CdrReader& reader, Point& msg);
void Deserialize(CdrReader& reader, Vector3& msg);
void Deserialize(CdrReader& reader, Quaternion& msg);
void Deserialize(CdrReader& reader, Pose& msg);
void Deserialize(CdrReader& reader, Twist& msg);
void Deserialize(CdrReader& reader, PoseWithCovariance& msg);
void Deserialize(CdrReader& reader, TwistWithCovariance& msg);
void Deserialize(CdrReader& reader, PoseStamped& msg);
void Deserialize(CdrReader& reader, Transform& msg);
void Deserialize(CdrReader& reader, TransformStamped& msg);
void Deserialize(CdrReader& reader, Odometry& msg);
void Deserialize(CdrReader& reader, Imu& msg);
void Deserialize(CdrReader& reader, JointState& msg);
void Deserialize(CdrReader& reader, TFMessage& msg);
void Deserialize(CdrReader& reader, HallReadings& msg);
void Deserialize(CdrReader& reader, WhiskerTruth& msg);

// A complete CDR message: encapsulation header + payload.
template <typename Msg>
std::vector<uint8_t> SerializeMessage(const Msg& msg) {
  CdrWriter writer;
  Serialize(writer, msg);
  return writer.TakeBytes();
}

template <typename Msg>
Msg DeserializeMessage(const uint8_t* data, size_t size) {
  CdrReader reader(data, size);
  Msg msg;
  Deserialize(reader, msg);
  return msg;
}
template <typename Msg>
Msg DeserializeMessage(const std::vector<uint8_t>& data) {
  return DeserializeMessage<Msg>(data.data(), data.size());
}

// The MCAP "ros2msg" schema data for a type name such as
// "nav_msgs/msg/Odometry": the type's .msg text, then for every dependency
// (depth-first, each once) a line of 80 '=', "MSG: pkg/Type" and its .msg
// text (formats.md 4). Throws for a type not listed in this header.
std::string Ros2MsgSchema(std::string_view type_name);

}  // namespace wb::ros
