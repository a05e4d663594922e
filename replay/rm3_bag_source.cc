#include "replay/rm3_bag_source.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/file_util.h"
#include "common/option_rules.h"
#include "io/dataset_reader.h"
#include "whisker_model/whisker_layout.h"

namespace wb {
namespace {

// The pose of `poses` at `stamp_ns`, which lies within their stamps: exactly a message's pose
// at its stamp, else translation linear and rotation slerped between the two around it.
// `cursor` only moves forward, since frames come in time order.
Eigen::Isometry3d PoseAt(const std::vector<BagPose>& poses, int64_t stamp_ns, size_t* cursor) {
  while (*cursor + 1 < poses.size() && poses[*cursor + 1].stamp_ns <= stamp_ns) ++*cursor;
  const BagPose& a = poses[*cursor];
  if (a.stamp_ns == stamp_ns || *cursor + 1 == poses.size()) return a.T_parent_child;
  const BagPose& b = poses[*cursor + 1];
  const double f = static_cast<double>(stamp_ns - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  const Eigen::Quaterniond qa(a.T_parent_child.linear()), qb(b.T_parent_child.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = qa.slerp(f, qb).toRotationMatrix();
  T.translation() = (1 - f) * a.T_parent_child.translation() + f * b.T_parent_child.translation();
  return T;
}

bool Covers(const std::vector<BagPose>& poses, int64_t stamp_ns) {
  return poses.front().stamp_ns <= stamp_ns && stamp_ns <= poses.back().stamp_ns;
}

}  // namespace

bool Rm3BagReplayOptions::IsValid(std::string* why) const {
  if (!topics.IsValid(why)) return false;
  for (size_t i = 0; i < loop_ends_s.size(); ++i) {
    if (!Require(std::isfinite(loop_ends_s[i]) && (i == 0 || loop_ends_s[i] > loop_ends_s[i - 1]),
                 "loop ends must be finite and increasing, got " + NumberText(loop_ends_s[i]) + " as end " +
                     std::to_string(i + 1),
                 why)) {
      return false;
    }
  }
  return true;
}

WhiskerUnits NominalRm3Units() {
  WhiskerUnits units;
  units.mounts = MakeRm3WhiskerLayout();
  units.model.hall.fast_8bit_readout = true;  // the driver's FASTMODE [rm3-ros: Whiskers_MUX_node.cpp]
  units.model.hall.polarization_scale_sigma = 0;
  units.model.hall.sensor_offset_sigma_m = 0;
  units.model.hall.sensor_tilt_sigma_rad = 0;
  units.model.hall.field_offset_sigma_mT = 0;
  return units;
}

namespace {

// The options, checked before anything is read.
const Rm3BagReplayOptions& Validated(const Rm3BagReplayOptions& bag) {
  std::string why;
  if (!bag.IsValid(&why)) throw std::invalid_argument("replay of a bag: " + why);
  return bag;
}

WhiskerUnits UnitsFor(const Rm3BagReplayOptions& bag) {
  if (bag.units_from.empty()) return NominalRm3Units();
  return UnitsOf(DatasetReader(bag.units_from).header());
}

}  // namespace

Rm3BagSource::Rm3BagSource(const std::string& path, const Rm3BagReplayOptions& bag, const WhiskerMask& mask,
                           const ReplayOptions& options)
    : bag_(Validated(bag)),
      reader_(path, bag.topics),
      units_(UnitsFor(bag)),
      front_end_(units_, mask, options) {}

DatasetProvenance Rm3BagSource::Provenance() const {
  if (sha256_.empty()) sha256_ = Sha256OfFile(reader_.path());
  DatasetProvenance d;
  d.path = reader_.path();
  d.sha256 = sha256_;
  d.seed = bag_.units_from.empty() ? 0 : units_.seed;
  d.track = "rm3 bag";
  d.loops = static_cast<int>(std::max<size_t>(bag_.loop_ends_s.size(), 1));
  d.library = reader_.library();
  d.sensor_rate_hz = frame_rate_hz();
  return d;
}

double Rm3BagSource::duration_s() const {
  const auto& odometry = reader_.odometry();
  return std::max(1e-9, static_cast<double>(odometry.back().stamp_ns - odometry.front().stamp_ns) * 1e-9);
}

std::vector<double> Rm3BagSource::LoopEnds(double last_stamp_s) const {
  std::vector<double> ends;
  for (double end_s : bag_.loop_ends_s) {
    if (end_s < last_stamp_s) ends.push_back(end_s);
  }
  ends.push_back(last_stamp_s);
  return ends;
}

uint64_t Rm3BagSource::ForEachFrame(const Visitor& visit) {
  const std::vector<BagPose>& odometry = reader_.odometry();
  const std::vector<BagPose>& truth = reader_.truth();
  const std::vector<BagImuSample>& imu = reader_.imu();
  size_t odometry_cursor = 0, truth_cursor = 0, imu_next = 0;
  Eigen::Isometry3d T_anchor = Eigen::Isometry3d::Identity();  // truth's world -> odom frame at the start
  uint64_t frames = 0;
  const auto pass_on = [&](const SimFrame& frame, const EstimatorFrame& input) { visit(frame.T_world_robot, input); };
  whisker_messages_ = reader_.ForEachScan([&](const Rm3WhiskerScan& scan) {
    const int64_t t = scan.stamp_ns;
    if (representation_.empty()) representation_ = Rm3RepresentationName(scan.representation);
    if (!Covers(odometry, t) || t < imu.front().stamp_ns || (!truth.empty() && !Covers(truth, t))) {
      ++scans_outside_coverage_;
      return;
    }
    SimFrame frame;
    frame.stamp_ns = t;
    frame.T_odom_robot = PoseAt(odometry, t, &odometry_cursor);
    if (!truth.empty()) {
      const Eigen::Isometry3d T_truth_robot = PoseAt(truth, t, &truth_cursor);
      if (frames == 0) T_anchor = frame.T_odom_robot * T_truth_robot.inverse();
      frame.T_world_robot = T_anchor * T_truth_robot;
    }
    // The IMU samples since the previous frame, averaged; the latest one if none is new.
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero(), accel_sum = Eigen::Vector3d::Zero();
    int samples = 0;
    for (; imu_next < imu.size() && imu[imu_next].stamp_ns <= t; ++imu_next, ++samples) {
      gyro_sum += imu[imu_next].gyro_radps;
      accel_sum += imu[imu_next].accel_mps2;
    }
    frame.gyro_radps = samples > 0 ? Eigen::Vector3d(gyro_sum / samples) : imu[imu_next - 1].gyro_radps;
    frame.accel_mps2 = samples > 0 ? Eigen::Vector3d(accel_sum / samples) : imu[imu_next - 1].accel_mps2;
    frame.hall_lsb = scan.reading_lsb;
    ++frames;
    front_end_.Add(frame, pass_on, ~scan.present | scan.has_error);
  });
  return frames;
}

void Rm3BagSource::Describe(RunResult* run) const {
  BagReplayReport report;
  report.whiskers_topic = bag_.topics.whiskers;
  report.odometry_topic = bag_.topics.odometry;
  report.imu_topic = bag_.topics.imu;
  report.truth_topic = bag_.topics.truth;
  report.units = bag_.units_from.empty() ? "nominal" : bag_.units_from;
  report.representation = representation_;
  report.whisker_messages = static_cast<int64_t>(whisker_messages_);
  report.scans_outside_coverage = scans_outside_coverage_;
  report.unavailable_readings = front_end_.unavailable_readings();
  report.unzeroed_whiskers = front_end_.unzeroed_whiskers();
  run->bag = report;
}

}  // namespace wb
