#include "io/internal/frame_assembler.h"

#include <bitset>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "io/internal/dataset_format.h"
#include "io/internal/dataset_reading.h"
#include "io/ros_messages.h"

namespace wb::internal {
namespace {

using dataset_format::WhiskerFrameId;

constexpr int kHallMin = -2048;  // TLV493D 12-bit readout, two's complement
constexpr int kHallMax = 2047;

// Turns the message stream into frames. Keeps one frame being assembled;
// errors name the stamp and topic of the message being checked.
class FrameAssembler {
 public:
  FrameAssembler(const std::string& path, const DatasetHeader& header,
                 const std::map<uint16_t, int>& topic_of_channel,
                 const std::function<void(const SimFrame&)>& on_frame)
      : path_(path), header_(header), topic_of_channel_(topic_of_channel), on_frame_(on_frame) {}

  void Add(const McapMessage& m) {
    const auto it = topic_of_channel_.find(m.channel_id);
    if (it == topic_of_channel_.end()) return;  // not a dataset topic
    topic_ = it->second;
    log_time_ns_ = m.log_time_ns;
    if (m.log_time_ns > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
      Fail("log_time does not fit int64", "a stamp in ns since the run start");
    if (m.publish_time_ns != m.log_time_ns)
      Fail("publish_time is " + std::to_string(m.publish_time_ns) + " ns",
           "publish_time = log_time");

    if (topic_ == kTfStatic) {
      AddStaticTransforms(m);
      return;
    }
    if (last_frame_ns_ && log_time_ns_ <= *last_frame_ns_) {
      Fail("stamp is not after the previous frame's stamp " + std::to_string(*last_frame_ns_) +
               " ns",
           "strictly increasing frame stamps, each per-frame topic once per frame");
    }
    if (frame_ns_ && log_time_ns_ != *frame_ns_) {
      Fail("the frame at " + std::to_string(*frame_ns_) + " ns lacks " + MissingTopics(),
           "all per-frame topics at one stamp before the next stamp");
    }
    if (received_[topic_])
      Fail("second message in one frame", "each per-frame topic once per frame");
    frame_ns_ = log_time_ns_;
    frame_.stamp_ns = static_cast<int64_t>(log_time_ns_);
    Decode(m);
    received_.set(topic_);
    if (!received_.all()) return;

    if (frame_count_ == 0 && tf_static_ns_ != frame_ns_)
      Fail("the first frame is complete without /tf_static",
           "/tf_static at the first frame's stamp");
    on_frame_(frame_);
    ++frame_count_;
    last_frame_ns_ = frame_ns_;
    frame_ns_.reset();
    received_.reset();
    frame_ = SimFrame{};
  }

  // Checks the end of the stream; returns the number of frames.
  uint64_t Finish() {
    if (frame_ns_) {
      log_time_ns_ = *frame_ns_;
      topic_ = 0;
      while (received_[topic_]) ++topic_;  // name the first missing topic
      Fail("the file ends inside the frame at " + std::to_string(*frame_ns_) + " ns, which lacks " +
               MissingTopics(),
           "every per-frame topic in every frame");
    }
    if (frame_count_ == 0 && tf_static_ns_) {
      log_time_ns_ = *tf_static_ns_;
      topic_ = kTfStatic;
      Fail("/tf_static without any frame", "/tf_static at the first frame's stamp");
    }
    return frame_count_;
  }

 private:
  [[noreturn]] void Fail(const std::string& what, const std::string& expected) const {
    throw std::runtime_error("DatasetReader: '" + path_ + "': " + what + ", at stamp " +
                             std::to_string(log_time_ns_) + " ns (topic " + kTopics[topic_].name +
                             "): expected " + expected);
  }

  std::string MissingTopics() const {
    std::string missing;
    for (int t = 0; t < kNumPerFrameTopics; ++t) {
      if (!received_[t]) missing += (missing.empty() ? "" : ", ") + std::string(kTopics[t].name);
    }
    return missing;
  }

  template <typename Msg>
  Msg Deserialize(const McapMessage& m) const {
    try {
      return ros::DeserializeMessage<Msg>(m.data);
    } catch (const std::runtime_error& e) {
      Fail(std::string("undecodable message (") + e.what() + ")",
           "a CDR " + std::string(Msg::kTypeName) + " message");
    }
  }

  void CheckHeader(const ros::Header& header, const char* field, const char* frame_id) const {
    const ros::Time& t = header.stamp;
    if (t.sec < 0 || t.nanosec >= 1'000'000'000u ||
        static_cast<uint64_t>(t.sec) * 1'000'000'000u + t.nanosec != log_time_ns_) {
      Fail(std::string(field) + ".stamp is " + std::to_string(t.sec) + " s " +
               std::to_string(t.nanosec) + " ns",
           "the message's log_time");
    }
    CheckName(header.frame_id, (std::string(field) + ".frame_id").c_str(), frame_id);
  }

  void CheckName(const std::string& actual, const char* field, const std::string& expected) const {
    if (actual != expected)
      Fail(std::string(field) + " is \"" + actual + "\"", "\"" + expected + "\"");
  }

  template <typename Vector>
  void CheckSize(const Vector& v, const char* field, size_t size) const {
    if (v.size() != size) {
      Fail(std::string(field) + " has " + std::to_string(v.size()) + " entries",
           std::to_string(size));
    }
  }

  double Finite(double value, const std::string& field) const {
    if (!std::isfinite(value)) Fail(field + " is " + NumberText(value), "a finite number");
    return value;
  }

  template <typename Xyz>  // ros::Point or ros::Vector3
  Eigen::Vector3d ToVector(const Xyz& v, const std::string& field) const {
    return {Finite(v.x, field + ".x"), Finite(v.y, field + ".y"), Finite(v.z, field + ".z")};
  }

  template <typename Xyz>
  Eigen::Isometry3d ToIsometry(const Xyz& translation, const ros::Quaternion& q,
                               const std::string& field) const {
    const std::optional<Eigen::Matrix3d> R = RotationOf(q.x, q.y, q.z, q.w);
    if (!R) {
      Fail(field + " rotation is (" + NumberText(q.x) + ", " + NumberText(q.y) + ", " +
               NumberText(q.z) + ", " + NumberText(q.w) + ")",
           "a finite unit quaternion");
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = *R;
    T.translation() = ToVector(translation, field + ".translation");
    return T;
  }

  void ReadOdometry(const McapMessage& m, const char* frame_id, const char* child_frame_id,
                    Eigen::Isometry3d* T, Eigen::Vector3d* v, Eigen::Vector3d* w) const {
    const auto odom = Deserialize<ros::Odometry>(m);
    CheckHeader(odom.header, "header", frame_id);
    CheckName(odom.child_frame_id, "child_frame_id", child_frame_id);
    *T = ToIsometry(odom.pose.pose.position, odom.pose.pose.orientation, "pose.pose");
    *v = ToVector(odom.twist.twist.linear, "twist.twist.linear");
    *w = ToVector(odom.twist.twist.angular, "twist.twist.angular");
  }

  void CheckScrewNames(const ros::JointState& joints) const {
    CheckSize(joints.name, "name", kNumScrews);
    for (int s = 0; s < kNumScrews; ++s) {
      CheckName(joints.name[s], ("name[" + std::to_string(s) + "]").c_str(), kScrewNames[s]);
    }
  }

  std::array<double, kNumScrews> ScrewValues(const std::vector<double>& values,
                                             const char* field) const {
    CheckSize(values, field, kNumScrews);
    std::array<double, kNumScrews> out;
    for (int s = 0; s < kNumScrews; ++s)
      out[s] = Finite(values[s], std::string(field) + "[" + std::to_string(s) + "]");
    return out;
  }

  void Decode(const McapMessage& m) {
    switch (topic_) {
      case kGroundTruthOdom:
        ReadOdometry(m, "world", "base_link_gt", &frame_.T_world_robot, &frame_.v_robot_mps,
                     &frame_.w_robot_radps);
        break;
      case kOdom:
        ReadOdometry(m, "odom", "base_link", &frame_.T_odom_robot, &frame_.odom_v_robot_mps,
                     &frame_.odom_w_robot_radps);
        break;
      case kImu: {
        const auto imu = Deserialize<ros::Imu>(m);
        CheckHeader(imu.header, "header", "base_link");
        frame_.gyro_radps = ToVector(imu.angular_velocity, "angular_velocity");
        frame_.accel_mps2 = ToVector(imu.linear_acceleration, "linear_acceleration");
        break;
      }
      case kScrewJointStates: {
        const auto joints = Deserialize<ros::JointState>(m);
        CheckHeader(joints.header, "header", "");
        CheckScrewNames(joints);
        frame_.screw_angle_rad = ScrewValues(joints.position, "position");
        frame_.screw_meas_radps = ScrewValues(joints.velocity, "velocity");
        break;
      }
      case kScrewCommand: {
        const auto command = Deserialize<ros::JointState>(m);
        CheckHeader(command.header, "header", "");
        CheckScrewNames(command);
        frame_.screw_cmd_radps = ScrewValues(command.velocity, "velocity");
        break;
      }
      case kTf: {
        // Duplicates the two odometry poses for tf users; only its shape is checked.
        const auto tf = Deserialize<ros::TFMessage>(m);
        CheckSize(tf.transforms, "transforms", 2);
        CheckHeader(tf.transforms[0].header, "transforms[0].header", "odom");
        CheckName(tf.transforms[0].child_frame_id, "transforms[0].child_frame_id", "base_link");
        CheckHeader(tf.transforms[1].header, "transforms[1].header", "world");
        CheckName(tf.transforms[1].child_frame_id, "transforms[1].child_frame_id", "base_link_gt");
        break;
      }
      case kHall:
        ReadHall(Deserialize<ros::HallReadings>(m));
        break;
      case kTruth:
        ReadTruth(Deserialize<ros::WhiskerTruth>(m));
        break;
    }
  }

  void ReadHall(const ros::HallReadings& hall) {
    CheckHeader(hall.header, "header", "base_link");
    if (hall.lsb_mt != header_.hall_lsb_mT) {
      Fail("lsb_mt is " + NumberText(hall.lsb_mt) + " mT",
           "the metadata hall_lsb_mT " + NumberText(header_.hall_lsb_mT) + " mT");
    }
    const std::array<const std::vector<int16_t>*, 3> axes = {&hall.bx_lsb, &hall.by_lsb,
                                                             &hall.bz_lsb};
    const std::array<const char*, 3> names = {"bx_lsb", "by_lsb", "bz_lsb"};
    for (int a = 0; a < 3; ++a) {
      CheckSize(*axes[a], names[a], kNumWhiskers);
      for (int i = 0; i < kNumWhiskers; ++i) {
        const int16_t value = (*axes[a])[i];
        if (value < kHallMin || value > kHallMax) {
          Fail(std::string(names[a]) + "[" + std::to_string(i) + "] is " + std::to_string(value),
               "a 12-bit reading in [" + std::to_string(kHallMin) + ", " +
                   std::to_string(kHallMax) + "]");
        }
        frame_.hall_lsb[i][a] = value;
      }
    }
  }

  void ReadTruth(const ros::WhiskerTruth& truth) {
    CheckHeader(truth.header, "header", "base_link");
    CheckSize(truth.tip_robot, "tip_robot", kNumWhiskers);
    CheckSize(truth.deflection_x_rad, "deflection_x_rad", kNumWhiskers);
    CheckSize(truth.deflection_y_rad, "deflection_y_rad", kNumWhiskers);
    CheckSize(truth.in_contact, "in_contact", kNumWhiskers);
    for (int i = 0; i < kNumWhiskers; ++i) {
      const std::string index = "[" + std::to_string(i) + "]";
      frame_.tip_robot_m[i] = ToVector(truth.tip_robot[i], "tip_robot" + index);
      frame_.deflection_rad[i] = {Finite(truth.deflection_x_rad[i], "deflection_x_rad" + index),
                                  Finite(truth.deflection_y_rad[i], "deflection_y_rad" + index)};
      frame_.in_contact[i] = truth.in_contact[i];
    }
  }

  // /tf_static: once, with (or before) the first frame, and the same mounts
  // as the metadata layout (both are written from DatasetInfo::mounts).
  void AddStaticTransforms(const McapMessage& m) {
    if (tf_static_ns_) Fail("second /tf_static message", "one, at the first frame's stamp");
    if (frame_count_ > 0 || (frame_ns_ && *frame_ns_ != log_time_ns_))
      Fail("/tf_static is not at the first frame's stamp", "/tf_static at the first frame's stamp");
    const auto tf = Deserialize<ros::TFMessage>(m);
    CheckSize(tf.transforms, "transforms", kNumWhiskers);
    for (int i = 0; i < kNumWhiskers; ++i) {
      const ros::TransformStamped& t = tf.transforms[i];
      const std::string field = "transforms[" + std::to_string(i) + "]";
      CheckHeader(t.header, (field + ".header").c_str(), "base_link");
      CheckName(t.child_frame_id, (field + ".child_frame_id").c_str(), WhiskerFrameId(i));
      const Eigen::Isometry3d T = ToIsometry(t.transform.translation, t.transform.rotation, field);
      if (T.matrix() != header_.mounts[i].T_robot_whisker.matrix()) {
        Fail(field + " differs from the metadata whisker_layout",
             "the same T_robot_whisker as the whisker_layout");
      }
    }
    tf_static_ns_ = log_time_ns_;
  }

  const std::string& path_;
  const DatasetHeader& header_;
  const std::map<uint16_t, int>& topic_of_channel_;
  const std::function<void(const SimFrame&)>& on_frame_;

  // The message being checked, for errors.
  int topic_ = 0;
  uint64_t log_time_ns_ = 0;

  SimFrame frame_;                    // being assembled
  std::optional<uint64_t> frame_ns_;  // its stamp, once a message of it arrived
  std::bitset<kNumPerFrameTopics> received_;
  std::optional<uint64_t> last_frame_ns_;
  std::optional<uint64_t> tf_static_ns_;
  uint64_t frame_count_ = 0;
};

}  // namespace

uint64_t AssembleFrames(const McapReader& mcap, const DatasetHeader& header,
                        const std::map<uint16_t, int>& topic_of_channel,
                        const std::function<void(const SimFrame&)>& on_frame) {
  FrameAssembler assembler(mcap.path(), header, topic_of_channel, on_frame);
  mcap.ForEachMessage([&](const McapMessage& m) { assembler.Add(m); });
  return assembler.Finish();
}

}  // namespace wb::internal
