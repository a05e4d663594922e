#include "io/ros_messages.h"

#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wb::ros {

Time TimeFromNanoseconds(int64_t stamp_ns) {
  constexpr int64_t kNsPerSecond = 1'000'000'000;
  // Floor division, so that negative stamps still get 0 <= nanosec < 1e9.
  int64_t sec = stamp_ns / kNsPerSecond;
  int64_t nanosec = stamp_ns % kNsPerSecond;
  if (nanosec < 0) {
    sec -= 1;
    nanosec += kNsPerSecond;
  }
  if (sec < INT32_MIN || sec > INT32_MAX) {
    throw std::runtime_error("TimeFromNanoseconds: stamp " + std::to_string(stamp_ns) +
                             " ns does not fit builtin_interfaces/Time (int32 seconds)");
  }
  return Time{static_cast<int32_t>(sec), static_cast<uint32_t>(nanosec)};
}

// ------------------------------------------------------------- ros2msg text

namespace {

// .msg texts keyed by "pkg/Type" (the form used on "MSG:" lines). Field lines
// are those of [ros2-interfaces]; the long upstream
// comments are left out, they do not affect decoding. Complex field types are
// written package-qualified so no reader has to resolve relative names.
// One table per group of packages; MsgTexts() joins them.
struct NamedMsgText {
  const char* name;  // "pkg/Type"
  const char* text;
};

// builtin_interfaces and std_msgs.
constexpr NamedMsgText kStdMsgTexts[] = {
    {"builtin_interfaces/Time",
     "int32 sec\n"
     "uint32 nanosec\n"},
    {"std_msgs/Header",
     "builtin_interfaces/Time stamp\n"
     "string frame_id\n"},
};

constexpr NamedMsgText kGeometryMsgTexts[] = {
    {"geometry_msgs/Point",
     "float64 x\n"
     "float64 y\n"
     "float64 z\n"},
    {"geometry_msgs/Vector3",
     "float64 x\n"
     "float64 y\n"
     "float64 z\n"},
    {"geometry_msgs/Quaternion",
     "float64 x 0\n"
     "float64 y 0\n"
     "float64 z 0\n"
     "float64 w 1\n"},
    {"geometry_msgs/Pose",
     "geometry_msgs/Point position\n"
     "geometry_msgs/Quaternion orientation\n"},
    {"geometry_msgs/Twist",
     "geometry_msgs/Vector3 linear\n"
     "geometry_msgs/Vector3 angular\n"},
    {"geometry_msgs/PoseWithCovariance",
     "geometry_msgs/Pose pose\n"
     "# Row-major 6x6 over (x, y, z, rotation about X, Y, Z).\n"
     "float64[36] covariance\n"},
    {"geometry_msgs/TwistWithCovariance",
     "geometry_msgs/Twist twist\n"
     "# Row-major 6x6 over (x, y, z, rotation about X, Y, Z).\n"
     "float64[36] covariance\n"},
    {"geometry_msgs/PoseStamped",
     "std_msgs/Header header\n"
     "geometry_msgs/Pose pose\n"},
    {"geometry_msgs/Transform",
     "geometry_msgs/Vector3 translation\n"
     "geometry_msgs/Quaternion rotation\n"},
    {"geometry_msgs/TransformStamped",
     "std_msgs/Header header\n"
     "string child_frame_id\n"
     "geometry_msgs/Transform transform\n"},
};

// nav_msgs, sensor_msgs and tf2_msgs.
constexpr NamedMsgText kNavSensorTfMsgTexts[] = {
    {"nav_msgs/Odometry",
     "# Pose in header.frame_id, twist in child_frame_id.\n"
     "std_msgs/Header header\n"
     "string child_frame_id\n"
     "geometry_msgs/PoseWithCovariance pose\n"
     "geometry_msgs/TwistWithCovariance twist\n"},
    {"sensor_msgs/Imu",
     "# covariance[0] = -1: that quantity has no estimate (REP-145).\n"
     "std_msgs/Header header\n"
     "geometry_msgs/Quaternion orientation\n"
     "float64[9] orientation_covariance\n"
     "geometry_msgs/Vector3 angular_velocity\n"
     "float64[9] angular_velocity_covariance\n"
     "geometry_msgs/Vector3 linear_acceleration\n"
     "float64[9] linear_acceleration_covariance\n"},
    {"sensor_msgs/JointState",
     "std_msgs/Header header\n"
     "string[] name\n"
     "float64[] position\n"
     "float64[] velocity\n"
     "float64[] effort\n"},
    // ROS 2 Humble's [ros2-interfaces: sensor_msgs/msg/PointCloud2.msg, PointField.msg], constants included.
    {"sensor_msgs/PointCloud2",
     "std_msgs/Header header\n"
     "uint32 height\n"
     "uint32 width\n"
     "sensor_msgs/PointField[] fields\n"
     "bool is_bigendian\n"
     "uint32 point_step\n"
     "uint32 row_step\n"
     "uint8[] data\n"
     "bool is_dense\n"},
    {"sensor_msgs/PointField",
     "uint8 INT8 = 1\n"
     "uint8 UINT8 = 2\n"
     "uint8 INT16 = 3\n"
     "uint8 UINT16 = 4\n"
     "uint8 INT32 = 5\n"
     "uint8 UINT32 = 6\n"
     "uint8 FLOAT32 = 7\n"
     "uint8 FLOAT64 = 8\n"
     "string name\n"
     "uint32 offset\n"
     "uint8 datatype\n"
     "uint32 count\n"},
    {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
};

// Our own messages.
constexpr NamedMsgText kWhiskerbenchMsgTexts[] = {
    {"whiskerbench_msgs/HallReadings",
     "# whiskerbench_msgs/msg/HallReadings: raw TLV493D readings of all whiskers, one frame\n"
     "std_msgs/Header header\n"
     "float32 lsb_mt          # field per LSB [mT] (0.098 mT for 12-bit readout)\n"
     "int16[] bx_lsb          # per whisker, in each sensor's own frame\n"
     "int16[] by_lsb\n"
     "int16[] bz_lsb\n"},
    {"whiskerbench_msgs/WhiskerTruth",
     "# whiskerbench_msgs/msg/WhiskerTruth: simulation ground truth per whisker (for testing "
     "only)\n"
     "std_msgs/Header header\n"
     "geometry_msgs/Point[] tip_robot   # tip position in base_link [m]\n"
     "float32[] deflection_x_rad        # mast deflection about the whisker frame x axis\n"
     "float32[] deflection_y_rad\n"
     "bool[] in_contact\n"},
};

// The RM3's, verbatim [rm3-ros: robominer_msgs/msg/WhiskerArray.msg, Whisker.msg, WhiskerPosInGrid.msg]:
// their package-relative field types resolve within robominer_msgs, as in ROS 2.
constexpr NamedMsgText kRobominerMsgTexts[] = {
    {"robominer_msgs/WhiskerArray",
     "std_msgs/Header header\n"
     "uint8 num_mux\n"
     "uint8 num_sensors\n"
     "string representation\n"
     "Whisker[] whiskers\n"},
    {"robominer_msgs/Whisker",
     "WhiskerPosInGrid pos\n"
     "bool has_error\n"
     "float32 x\n"
     "float32 y\n"
     "float32 z\n"},
    {"robominer_msgs/WhiskerPosInGrid",
     "uint8 row_num\n"
     "uint8 col_num\n"
     "float32 offset_y\n"},
};

const std::map<std::string, std::string, std::less<>>& MsgTexts() {
  static const std::map<std::string, std::string, std::less<>> texts = [] {
    std::map<std::string, std::string, std::less<>> map;
    const auto add = [&map](const auto& group) {
      for (const NamedMsgText& t : group) map.emplace(t.name, t.text);
    };
    add(kStdMsgTexts);
    add(kGeometryMsgTexts);
    add(kNavSensorTfMsgTexts);
    add(kWhiskerbenchMsgTexts);
    add(kRobominerMsgTexts);
    return map;
  }();
  return texts;
}

const std::string& MsgText(std::string_view short_name) {
  const auto it = MsgTexts().find(short_name);
  if (it == MsgTexts().end()) {
    throw std::runtime_error("Ros2MsgSchema: no .msg definition for '" + std::string(short_name) +
                             "'; expected one of the types in io/ros_messages.h");
  }
  return it->second;
}

bool IsPrimitiveType(const std::string& type) {
  static const std::set<std::string, std::less<>> primitives = {
      "bool",  "byte",   "char",   "float32", "float64", "int8",   "uint8",  "int16",
      "uint16", "int32", "uint32", "int64",   "uint64",  "string", "wstring"};
  return primitives.count(type.substr(0, type.find("<="))) != 0;  // "string<=10" is bounded
}

// The complex field types of a .msg text of package 'package' in field order: the first
// token of each field line, minus any array suffix, unless primitive; a type without a
// package is of 'package' ([ros2-interfaces]: "Whisker" in robominer_msgs is robominer_msgs/Whisker).
std::vector<std::string> Dependencies(const std::string& text, const std::string& package) {
  std::vector<std::string> deps;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream tokens(line.substr(0, line.find('#')));
    std::string type;
    if (!(tokens >> type)) continue;
    type = type.substr(0, type.find('['));
    if (IsPrimitiveType(type)) continue;
    deps.push_back(type.find('/') == std::string::npos ? package + "/" + type : type);
  }
  return deps;
}

std::string PackageOf(const std::string& short_name) { return short_name.substr(0, short_name.find('/')); }

void AppendDependencies(const std::string& text, const std::string& package, std::set<std::string>& done,
                        std::string& out) {
  for (const std::string& dep : Dependencies(text, package)) {
    if (!done.insert(dep).second) continue;
    const std::string& dep_text = MsgText(dep);
    out += std::string(80, '=') + "\nMSG: " + dep + "\n" + dep_text;
    AppendDependencies(dep_text, PackageOf(dep), done, out);
  }
}

}  // namespace

std::string Ros2MsgSchema(std::string_view type_name) {
  // "pkg/msg/Type" -> "pkg/Type".
  const size_t slash = type_name.find("/msg/");
  if (slash == std::string_view::npos) {
    throw std::runtime_error("Ros2MsgSchema: type name '" + std::string(type_name) +
                             "' is not of the form 'pkg/msg/Type'");
  }
  const std::string short_name =
      std::string(type_name.substr(0, slash)) + "/" + std::string(type_name.substr(slash + 5));
  const std::string& top_text = MsgText(short_name);
  std::string schema = top_text;
  std::set<std::string> done = {short_name};
  AppendDependencies(top_text, PackageOf(short_name), done, schema);
  return schema;
}

}  // namespace wb::ros
