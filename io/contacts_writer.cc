#include "io/contacts_writer.h"

#include <cstring>
#include <stdexcept>

#include "io/internal/dataset_format.h"
#include "io/internal/frame_messages.h"

namespace wb {
namespace {

// Appends `size` bytes of `bits`, least significant first: the cloud says
// is_bigendian = false whatever the machine.
void AppendLittleEndian(uint64_t bits, size_t size, std::vector<uint8_t>& out) {
  for (size_t i = 0; i < size; ++i) out.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

void AppendFloat32(double value, std::vector<uint8_t>& out) {
  const float f = static_cast<float>(value);
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  AppendLittleEndian(bits, sizeof bits, out);
}

std::vector<ros::PointField> ContactFields() {
  using F = ros::PointField;
  return {{"x", 0, F::kFloat32, 1}, {"y", 4, F::kFloat32, 1}, {"z", 8, F::kFloat32, 1}, {"whisker", 12, F::kUint16, 1}};
}

}  // namespace

ros::PointCloud2 ContactCloud(const ros::Header& header, const std::vector<WhiskerContact>& contacts) {
  ros::PointCloud2 cloud;
  cloud.header = header;
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(contacts.size());
  cloud.fields = ContactFields();
  cloud.is_bigendian = false;
  cloud.point_step = kContactPointStepBytes;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.reserve(cloud.row_step);
  for (const WhiskerContact& c : contacts) {
    for (int axis = 0; axis < 3; ++axis) AppendFloat32(c.tip_robot_m[axis], cloud.data);
    AppendLittleEndian(static_cast<uint16_t>(c.whisker), 2, cloud.data);
    AppendLittleEndian(0, 2, cloud.data);  // padding to the point step
    cloud.is_dense = cloud.is_dense && c.tip_robot_m.allFinite();
  }
  return cloud;
}

ContactsWriter::ContactsWriter(std::ostream& out, const McapWriterOptions& mcap,
                               const std::map<int, Eigen::Isometry3d>& T_robot_whisker,
                               const std::map<std::string, std::string>& metadata)
    : mcap_(out, mcap), T_robot_whisker_(T_robot_whisker) {
  contacts_channel_ = AddTopic(kContactsTopic, ros::PointCloud2::kTypeName, "");
  odom_channel_ = AddTopic("/odom", ros::Odometry::kTypeName, "");
  tf_channel_ = AddTopic("/tf", ros::TFMessage::kTypeName, "");
  tf_static_channel_ = AddTopic("/tf_static", ros::TFMessage::kTypeName, internal::kTransientLocalQos);
  mcap_.AddMetadata("whiskerbench_export", metadata);
}

uint16_t ContactsWriter::AddTopic(const std::string& topic, std::string_view type_name, const std::string& qos) {
  auto it = schema_ids_.find(type_name);
  if (it == schema_ids_.end()) {
    const uint16_t id = mcap_.AddSchema(type_name, "ros2msg", ros::Ros2MsgSchema(type_name));
    it = schema_ids_.emplace(std::string(type_name), id).first;
  }
  return mcap_.AddChannel(it->second, topic, "cdr", {{"offered_qos_profiles", qos}});
}

template <typename Msg>
void ContactsWriter::Publish(uint16_t channel_id, int64_t stamp_ns, const Msg& msg) {
  const auto time_ns = static_cast<uint64_t>(stamp_ns);
  mcap_.Write(channel_id, next_sequence_[channel_id]++, time_ns, time_ns, ros::SerializeMessage(msg));
}

void ContactsWriter::Write(const SimFrame& frame, const std::vector<WhiskerContact>& contacts) {
  const int64_t t = frame.stamp_ns;
  if (t < 0 || t <= last_stamp_ns_) {
    throw std::runtime_error("ContactsWriter::Write: frame stamp " + std::to_string(t) +
                             " ns; expected >= 0 and above the previous stamp " + std::to_string(last_stamp_ns_) +
                             " ns");
  }
  const ros::Time stamp = ros::TimeFromNanoseconds(t);
  if (last_stamp_ns_ < 0) {
    ros::TFMessage tf_static;
    for (const auto& [whisker, T] : T_robot_whisker_) {
      tf_static.transforms.push_back(
          internal::ToTransformStamped({stamp, "base_link"}, dataset_format::WhiskerFrameId(whisker), T));
    }
    Publish(tf_static_channel_, t, tf_static);
  }
  last_stamp_ns_ = t;
  Publish(contacts_channel_, t, ContactCloud({stamp, "base_link"}, contacts));
  Publish(odom_channel_, t, internal::WheelOdometry(frame, stamp));
  ros::TFMessage tf;
  tf.transforms.push_back(internal::ToTransformStamped({stamp, "odom"}, "base_link", frame.T_odom_robot));
  Publish(tf_channel_, t, tf);
}

void ContactsWriter::Finish() { mcap_.Finish(); }

}  // namespace wb
