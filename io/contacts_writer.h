#pragma once

// What the replay's estimators see, as a ROS 2 MCAP file that an existing
// ROS 2 SLAM can play (`whiskerbench export`; docs/dataset.md, "Export for
// ROS 2 SLAM"): per frame the whisker tips in contact as
// sensor_msgs/msg/PointCloud2 on /whiskers/contacts (base_link), and the
// robot's own odometry on /odom and /tf (odom -> base_link), built as
// DatasetWriter builds them; /tf_static (base_link -> whisker_NN of the
// enabled whiskers only) once, with the first frame. Same calls give the same
// bytes (McapWriter).

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "io/mcap_writer.h"
#include "io/ros_messages.h"
#include "robot_model/sim_frame.h"

namespace wb {

// A whisker tip in contact, in the robot frame (base_link).
struct WhiskerContact {
  int whisker = 0;  // array * 8 + column (whisker_model/whisker_layout.h)
  Eigen::Vector3d tip_robot_m = Eigen::Vector3d::Zero();
};

// The point layout of every contact cloud, little-endian: x, y, z float32 [m]
// at bytes 0, 4, 8, the whisker index uint16 at 12, two zero bytes of padding
// so that every point's floats stay 4-byte aligned.
inline constexpr uint32_t kContactPointStepBytes = 16;

// One frame's contacts as an unordered cloud: height 1, width = number of
// contacts, also 0 for a frame without contact (a SLAM must hear that nothing
// touched). is_dense tells whether every tip is finite.
ros::PointCloud2 ContactCloud(const ros::Header& header, const std::vector<WhiskerContact>& contacts);

// The topics of an export.
inline constexpr char kContactsTopic[] = "/whiskers/contacts";

class ContactsWriter {
 public:
  // Writes the MCAP header, schemas, channels and the "whiskerbench_export"
  // metadata record (`metadata`) to `out`, which must outlive the writer.
  // `T_robot_whisker` holds the enabled whiskers' mounts by whisker index, for
  // /tf_static. Throws std::runtime_error("McapWriter: ...") for invalid
  // `mcap` options (a chunk compression it does not know among them).
  ContactsWriter(std::ostream& out, const McapWriterOptions& mcap,
                 const std::map<int, Eigen::Isometry3d>& T_robot_whisker,
                 const std::map<std::string, std::string>& metadata);
  ContactsWriter(const ContactsWriter&) = delete;
  ContactsWriter& operator=(const ContactsWriter&) = delete;

  // One frame: its contact cloud, /odom and /tf at frame.stamp_ns (log time =
  // publish time = header stamp, as in a dataset), /tf_static before the
  // first. Stamps must be >= 0 and increase.
  void Write(const SimFrame& frame, const std::vector<WhiskerContact>& contacts);

  // Closes the MCAP file (summary, footer) and flushes `out`.
  void Finish();

 private:
  uint16_t AddTopic(const std::string& topic, std::string_view type_name, const std::string& qos);
  template <typename Msg>
  void Publish(uint16_t channel_id, int64_t stamp_ns, const Msg& msg);

  McapWriter mcap_;
  std::map<int, Eigen::Isometry3d> T_robot_whisker_;
  std::map<std::string, uint16_t, std::less<>> schema_ids_;  // type name -> schema id
  uint16_t contacts_channel_ = 0, odom_channel_ = 0, tf_channel_ = 0, tf_static_channel_ = 0;
  std::map<uint16_t, uint32_t> next_sequence_;  // channel -> Message sequence number
  int64_t last_stamp_ns_ = -1;  // none yet
};

}  // namespace wb
