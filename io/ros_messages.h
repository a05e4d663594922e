#pragma once

// The ROS 2 message types the bench records, as plain structs with CDR
// (de)serialisation and their ros2msg schema text for MCAP Schema records
// ([mcap-spec: registry.md, ros2 profile]; [ros2-interfaces]; [foxglove-cdr: CdrWriter.ts]).
//
// Field names and order follow the .msg definitions of ros2/common_interfaces
// exactly, since readers decode by the embedded schema text; the structs live
// in wb::ros so that "Pose" or "Imu" cannot collide with the bench's own types.
// Each lists its fields in that order once, in WireFields(), for both writing
// and reading.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "io/cdr.h"

namespace wb::ros {

// builtin_interfaces/Time. Time since the run start here (SimFrame::stamp_ns).
struct Time {
  static constexpr std::string_view kTypeName = "builtin_interfaces/msg/Time";
  int32_t sec = 0;
  uint32_t nanosec = 0;
  auto WireFields() { return std::tie(sec, nanosec); }
};
// Splits nanoseconds into sec + nanosec (0 <= nanosec < 1e9). Throws if the
// seconds do not fit the int32 field.
Time TimeFromNanoseconds(int64_t stamp_ns);
// The inverse: sec * 1e9 + nanosec.
inline int64_t NanosecondsFromTime(const Time& t) { return int64_t{t.sec} * 1'000'000'000 + t.nanosec; }

struct Header {
  static constexpr std::string_view kTypeName = "std_msgs/msg/Header";
  Time stamp;
  std::string frame_id;
  auto WireFields() { return std::tie(stamp, frame_id); }
};

struct Point {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Point";
  static constexpr size_t kMinCdrBytes = 24;  // 3 float64
  double x = 0, y = 0, z = 0;
  auto WireFields() { return std::tie(x, y, z); }
};

struct Vector3 {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Vector3";
  double x = 0, y = 0, z = 0;
  auto WireFields() { return std::tie(x, y, z); }
};

// Scalar-last, w defaults to 1 as in the .msg file (identity rotation).
struct Quaternion {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Quaternion";
  double x = 0, y = 0, z = 0, w = 1;
  auto WireFields() { return std::tie(x, y, z, w); }
};

struct Pose {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Pose";
  Point position;
  Quaternion orientation;
  auto WireFields() { return std::tie(position, orientation); }
};

struct Twist {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Twist";
  Vector3 linear;
  Vector3 angular;
  auto WireFields() { return std::tie(linear, angular); }
};

// Covariances are row-major 6x6 over (x, y, z, rot_x, rot_y, rot_z).
struct PoseWithCovariance {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseWithCovariance";
  Pose pose;
  std::array<double, 36> covariance{};
  auto WireFields() { return std::tie(pose, covariance); }
};

struct TwistWithCovariance {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/TwistWithCovariance";
  Twist twist;
  std::array<double, 36> covariance{};
  auto WireFields() { return std::tie(twist, covariance); }
};

struct PoseStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/PoseStamped";
  Header header;
  Pose pose;
  auto WireFields() { return std::tie(header, pose); }
};

struct Transform {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/Transform";
  Vector3 translation;
  Quaternion rotation;
  auto WireFields() { return std::tie(translation, rotation); }
};

// Pose of child_frame_id in header.frame_id.
struct TransformStamped {
  static constexpr std::string_view kTypeName = "geometry_msgs/msg/TransformStamped";
  static constexpr size_t kMinCdrBytes = 56;  // at least its Transform: 7 float64
  Header header;
  std::string child_frame_id;
  Transform transform;
  auto WireFields() { return std::tie(header, child_frame_id, transform); }
};

// Pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  static constexpr std::string_view kTypeName = "nav_msgs/msg/Odometry";
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
  auto WireFields() { return std::tie(header, child_frame_id, pose, twist); }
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
  auto WireFields() {
    return std::tie(header, orientation, orientation_covariance, angular_velocity, angular_velocity_covariance,
                    linear_acceleration, linear_acceleration_covariance);
  }
};

struct JointState {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/JointState";
  Header header;
  std::vector<std::string> name;
  std::vector<double> position;
  std::vector<double> velocity;
  std::vector<double> effort;
  auto WireFields() { return std::tie(header, name, position, velocity, effort); }
};

// One channel of a PointCloud2's points; datatype is one of the constants, as ROS 2 Humble
// defines them [ros2-interfaces: sensor_msgs/msg/PointField.msg].
struct PointField {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/PointField";
  static constexpr size_t kMinCdrBytes = 14;  // string (length + NUL), uint32, uint8, uint32, without padding
  static constexpr uint8_t kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7,
                           kFloat64 = 8;
  std::string name;
  uint32_t offset = 0;  // bytes from the start of a point
  uint8_t datatype = 0;
  uint32_t count = 0;   // elements of the field
  auto WireFields() { return std::tie(name, offset, datatype, count); }
};

// Points as a binary blob laid out by `fields`: height rows of width points, point_step bytes a point.
struct PointCloud2 {
  static constexpr std::string_view kTypeName = "sensor_msgs/msg/PointCloud2";
  Header header;
  uint32_t height = 0;
  uint32_t width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0;  // bytes a point
  uint32_t row_step = 0;    // bytes a row
  std::vector<uint8_t> data;  // row_step * height bytes
  bool is_dense = false;      // no invalid (non-finite) points
  auto WireFields() {
    return std::tie(header, height, width, fields, is_bigendian, point_step, row_step, data, is_dense);
  }
};

struct TFMessage {
  static constexpr std::string_view kTypeName = "tf2_msgs/msg/TFMessage";
  std::vector<TransformStamped> transforms;
  auto WireFields() { return std::tie(transforms); }
};

// Our raw whisker readings: one entry per whisker, in whisker index order.
struct HallReadings {
  static constexpr std::string_view kTypeName = "whiskerbench_msgs/msg/HallReadings";
  Header header;
  float lsb_mt = 0;  // field per LSB [mT]
  std::vector<int16_t> bx_lsb;
  std::vector<int16_t> by_lsb;
  std::vector<int16_t> bz_lsb;
  auto WireFields() { return std::tie(header, lsb_mt, bx_lsb, by_lsb, bz_lsb); }
};

// Our simulation ground truth per whisker, in whisker index order.
struct WhiskerTruth {
  static constexpr std::string_view kTypeName = "whiskerbench_msgs/msg/WhiskerTruth";
  Header header;
  std::vector<Point> tip_robot;  // [m] in base_link
  std::vector<float> deflection_x_rad;
  std::vector<float> deflection_y_rad;
  std::vector<bool> in_contact;
  auto WireFields() { return std::tie(header, tip_robot, deflection_x_rad, deflection_y_rad, in_contact); }
};

// The RM3 driver's whisker messages, package robominer_msgs as the RM3 defines them
// [rm3-ros: robominer_msgs/msg/WhiskerArray.msg, Whisker.msg, WhiskerPosInGrid.msg]. Field names
// are the driver's own, so the units are not in them: they depend on WhiskerArray::representation
// (io/rm3_whiskers.h).
struct WhiskerPosInGrid {
  static constexpr std::string_view kTypeName = "robominer_msgs/msg/WhiskerPosInGrid";
  uint8_t row_num = 0;  // multiplexer
  uint8_t col_num = 0;  // sensor on that multiplexer
  float offset_y = 0;   // the driver's row stagger, in grid columns
  auto WireFields() { return std::tie(row_num, col_num, offset_y); }
};

struct Whisker {
  static constexpr std::string_view kTypeName = "robominer_msgs/msg/Whisker";
  static constexpr size_t kMinCdrBytes = 19;  // 2 uint8, bool, 4 float32, without padding
  WhiskerPosInGrid pos;
  bool has_error = false;
  float x = 0, y = 0, z = 0;
  auto WireFields() { return std::tie(pos, has_error, x, y, z); }
};

struct WhiskerArray {
  static constexpr std::string_view kTypeName = "robominer_msgs/msg/WhiskerArray";
  Header header;
  uint8_t num_mux = 0;
  uint8_t num_sensors = 0;
  std::string representation;  // "Spherical" or "Cartesian"
  std::vector<Whisker> whiskers;
  auto WireFields() { return std::tie(header, num_mux, num_sensors, representation, whiskers); }
};

// How one field goes over the wire, by its type: a nested message by its own
// fields, a std::array as a fixed array, a std::vector as a sequence (of
// messages, whose least size bounds the count a reader accepts: kMinCdrBytes),
// anything else as a primitive (cdr.h).
template <typename T, typename = void>
struct IsMessage : std::false_type {};
template <typename T>
struct IsMessage<T, std::void_t<decltype(T::kTypeName)>> : std::true_type {};

template <class Archive, typename T>
void Field(Archive& a, T& field) {
  if constexpr (IsMessage<T>::value) {
    Fields(a, field);
  } else {
    a.Value(field);
  }
}
template <class Archive, typename T, size_t N>
void Field(Archive& a, std::array<T, N>& field) {
  a.FixedArray(field);
}
template <class Archive, typename T>
void Field(Archive& a, std::vector<T>& field) {
  if constexpr (IsMessage<T>::value) {
    a.Messages(field, T::kMinCdrBytes);
  } else {
    a.Sequence(field);
  }
}

// A message's fields in .msg order ([foxglove-cdr: CdrWriter.ts]; [dds-xtypes: 7.6.2.1.2]), listed once for both
// directions by its WireFields(): Fields(CdrWriteArchive&, msg) writes them, Fields(CdrReadArchive&, msg) reads
// them (cdr.h).
template <class Archive, typename Msg>
void Fields(Archive& a, Msg& m) {
  std::apply([&a](auto&... fields) { (Field(a, fields), ...); }, m.WireFields());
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
