#include "replay/replay_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/dataset_reader.h"
#include "io/pcd.h"
#include "common/file_util.h"
#include "io/trajectory.h"
#include "robot_model/tracks.h"
#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"
#include "common/record_spool.h"
#include "whiskerbench/version.h"

namespace wb {

namespace {

double StampSeconds(int64_t stamp_ns) { return static_cast<double>(stamp_ns) * 1e-9; }

StampedPose Stamped(int64_t stamp_ns, const Eigen::Isometry3d& T) { return {StampSeconds(stamp_ns), T}; }

nlohmann::json ThesisErrorsJson(const ThesisErrors& e) {
  return {{"rmse_m", e.rmse_m}, {"centralized_rmse_m", e.centralized_rmse_m}, {"count", e.count}};
}

nlohmann::json StatsJson(const ErrorStatistics& s) {
  return {{"rmse_m", s.rmse_m}, {"mean_m", s.mean_m}, {"median_m", s.median_m}, {"std_m", s.std_m},
          {"min_m", s.min_m},   {"max_m", s.max_m},   {"count", s.count}};
}

// One frame's poses, kept on disk while the replay runs (record_spool.h): a
// 1 km run has 537 588 frames.
struct FramePoses {
  int64_t stamp_ns = 0;
  PoseRecord ground_truth, odometry, estimate;
};
using FrameSpool = RecordSpool<FramePoses>;

enum class Path { kGroundTruth, kOdometry, kEstimate };

StampedPose PoseOf(const FramePoses& f, Path path) {
  const PoseRecord& r = path == Path::kGroundTruth ? f.ground_truth : path == Path::kOdometry ? f.odometry : f.estimate;
  return Stamped(f.stamp_ns, FromPoseRecord(r));
}

// Ground truth against odometry or the estimate, read from the spool in every pass.
class SpooledPairs : public PosePairs {
 public:
  SpooledPairs(const FrameSpool& frames, Path path) : frames_(frames), path_(path) {}
  size_t size() const override { return frames_.size(); }
  void ForEach(const Visitor& visit) const override {
    frames_.ForEach([&](const FramePoses& f) { visit(PoseOf(f, Path::kGroundTruth), PoseOf(f, path_)); });
  }

 private:
  const FrameSpool& frames_;
  Path path_;
};

PoseStream SpooledPath(const FrameSpool& frames, Path path) {
  return [&frames, path](const std::function<void(const StampedPose&)>& visit) {
    frames.ForEach([&](const FramePoses& f) { visit(PoseOf(f, path)); });
  };
}

// An accepted loop closure is false when its relative pose disagrees with the
// ground truth's by more than this (SLAM issue: 0.2 m or 5 deg).
constexpr double kFalseLoopTranslation_m = 0.2;
constexpr double kFalseLoopRotation_deg = 5.0;

struct LoopClosureCounts {
  int accepted = 0;
  int rejected = 0;
  int false_accepted = 0;
  nlohmann::json each = nlohmann::json::array();  // per accepted closure: stamps and error against the truth
};

LoopClosureCounts ScoreLoopClosures(const std::vector<LoopClosure>& accepted, int rejected, const FrameSpool& frames) {
  std::set<int64_t> closure_stamps_ns;
  for (const LoopClosure& c : accepted) closure_stamps_ns.insert({c.from_stamp_ns, c.to_stamp_ns});
  std::map<int64_t, Eigen::Isometry3d> truth_at;  // ground truth at the closures' stamps only
  frames.ForEach([&](const FramePoses& f) {
    if (closure_stamps_ns.count(f.stamp_ns) != 0) truth_at[f.stamp_ns] = FromPoseRecord(f.ground_truth);
  });
  LoopClosureCounts counts;
  counts.accepted = static_cast<int>(accepted.size());
  counts.rejected = rejected;
  for (const LoopClosure& c : accepted) {
    const auto from = truth_at.find(c.from_stamp_ns);
    const auto to = truth_at.find(c.to_stamp_ns);
    if (from == truth_at.end() || to == truth_at.end()) {
      throw std::logic_error("loop closure between stamps " + std::to_string(c.from_stamp_ns) + " and " +
                             std::to_string(c.to_stamp_ns) + " ns names a frame the estimator never saw");
    }
    const Eigen::Isometry3d error = (from->second.inverse() * to->second).inverse() * c.T_from_to;
    const double rotation_deg = Eigen::AngleAxisd(error.rotation()).angle() * 180.0 / M_PI;
    const bool wrong = error.translation().norm() > kFalseLoopTranslation_m || rotation_deg > kFalseLoopRotation_deg;
    counts.false_accepted += wrong;
    counts.each.push_back({{"from_s", c.from_stamp_ns * 1e-9},
                           {"to_s", c.to_stamp_ns * 1e-9},
                           {"error_m", error.translation().norm()},
                           {"error_deg", rotation_deg},
                           {"false", wrong}});
  }
  return counts;
}

std::string SummaryMarkdown(const nlohmann::json& j, const std::vector<LoopErrors>& odom,
                            const std::vector<LoopErrors>& est) {
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md.precision(3);
  md << "# Replay: " << j["dataset"]["track"].get<std::string>() << ", configuration "
     << j["configuration"].get<std::string>() << ", estimator " << j["estimator"].get<std::string>() << "\n\n";
  md << "Dataset `" << j["dataset"]["path"].get<std::string>() << "` (seed " << j["dataset"]["seed"].get<uint64_t>()
     << ", sha256 `" << j["dataset"]["sha256"].get<std::string>().substr(0, 16) << "...`), "
     << j["frames"].get<int64_t>() << " frames, " << j["enabled_whiskers"].get<int>() << " whiskers enabled.\n\n";
  md << "| loop | odometry RMSE [m] | estimate RMSE [m] | difference [%] | odometry centralized [m] | estimate "
        "centralized [m] |\n|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < odom.size(); ++k) {
    md << "| " << k + 1 << " | " << odom[k].up_to_loop_end.rmse_m << " | " << est[k].up_to_loop_end.rmse_m << " | ";
    md.precision(1);
    md << ImprovementOverOdometryPercent(odom[k].up_to_loop_end.rmse_m, est[k].up_to_loop_end.rmse_m) << " | ";
    md.precision(3);
    md << odom[k].up_to_loop_end.centralized_rmse_m << " | " << est[k].up_to_loop_end.centralized_rmse_m << " |\n";
  }
  md << "\nRMSE of thesis eq. 1 over the path from the start to the end of each loop; difference = (odometry - "
        "estimate) / odometry.\n\n";
  md << "Whisker tips from the inverse model against the true tips (enabled whiskers in contact): median "
     << j["tip_error"]["median_m"].get<double>() * 1e3 << " mm, max " << j["tip_error"]["max_m"].get<double>() * 1e3
     << " mm over " << j["tip_error"]["count"].get<size_t>() << " tips. Map: " << j["map_points"].get<size_t>()
     << " points (`map.pcd`).\n";
  return md.str();
}

}  // namespace

// The sensor model the dataset was recorded with, from its "parameters" metadata
// (robot_model SimulationOptionsToJson); defaults where a key is absent.
void SensorModelFromParameters(const std::string& parameters_json, HallUnitGeometry* geometry,
                               HallSensorOptions* options) {
  if (parameters_json.empty()) return;
  const nlohmann::json p = nlohmann::json::parse(parameters_json);
  if (!p.contains("hall")) return;
  const nlohmann::json& h = p["hall"];
  options->noise_sigma_mT = h.value("noise_sigma_mT", options->noise_sigma_mT);
  options->lsb_mT = h.value("lsb_mT", options->lsb_mT);
  options->linear_range_mT = h.value("linear_range_mT", options->linear_range_mT);
  options->fast_8bit_readout = h.value("fast_8bit_readout", options->fast_8bit_readout);
  geometry->magnet.diameter_m = h.value("magnet_diameter_m", geometry->magnet.diameter_m);
  geometry->magnet.height_m = h.value("magnet_height_m", geometry->magnet.height_m);
  geometry->magnet.polarization_T = h.value("polarization_T", geometry->magnet.polarization_T);
  geometry->pivot_to_magnet_centre_m = h.value("pivot_to_magnet_centre_m", geometry->pivot_to_magnet_centre_m);
  geometry->magnet_to_sensor_gap_m = h.value("magnet_to_sensor_gap_m", geometry->magnet_to_sensor_gap_m);
}

TrackOptions TrackOptionsOfDataset(const DatasetHeader& header) {
  TrackOptions track;
  track.name = header.track;
  track.loops = header.loops;
  if (header.parameters_json.empty()) return track;
  const nlohmann::json p = nlohmann::json::parse(header.parameters_json);
  if (!p.contains("track")) return track;
  const nlohmann::json& t = p["track"];
  // Not the dataset's seed: that seeds the noise; the random track's layout has its own (tracks.h).
  track.seed = t.value("seed", track.seed);
  track.speed_mps = t.value("speed_mps", track.speed_mps);
  track.spin_rate_radps = t.value("spin_rate_radps", track.spin_rate_radps);
  track.settle_s = t.value("settle_s", track.settle_s);
  track.spin_warmup_turns = t.value("spin_warmup_turns", track.spin_warmup_turns);
  if (t.contains("start")) {
    const nlohmann::json& start = t["start"];
    track.start = Pose2{start.at("x_m").get<double>(), start.at("y_m").get<double>(), start.at("yaw_rad").get<double>()};
  }
  return track;
}

NormalisedReading NormaliseReading(int whisker, const std::array<int16_t, 3>& reading_lsb,
                                   const HallSensorOptions& hall) {
  NormalisedReading normalised;
  normalised.whisker = whisker;
  for (int a = 0; a < 3; ++a) {
    const double field_mT = reading_lsb[static_cast<size_t>(a)] * hall.lsb_mT;
    normalised.field_01[static_cast<size_t>(a)] = static_cast<float>(
        std::clamp((field_mT + hall.linear_range_mT) / (2.0 * hall.linear_range_mT), 0.0, 1.0));
  }
  return normalised;
}

ReplayResult RunReplay(const std::string& dataset_path, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress) {
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  std::unique_ptr<Estimator> estimator = MakeEstimator(options.estimator, options.map_voxel_size_m, options.estimator_parameters);
  if (options.zeroing_frames < 1) throw std::invalid_argument("zeroing needs at least one frame");
  const DatasetReader reader(dataset_path);
  const DatasetHeader& header = reader.header();
  MakeDirectories(output_dir);

  HallUnitGeometry geometry;
  HallSensorOptions hall;
  SensorModelFromParameters(header.parameters_json, &geometry, &hall);
  // One calibrated inverse per enabled unit, from the dataset's own rig sweep.
  std::vector<std::unique_ptr<WhiskerInverse>> inverse(kNumWhiskers);
  for (int w = 0; w < kNumWhiskers; ++w) {
    if (!mask.test(static_cast<size_t>(w))) continue;
    const WhiskerCalibration calibration =
        FitWhiskerCalibration(SimulateCalibrationSweep(header.seed, w, geometry, hall, {}), geometry, hall);
    inverse[static_cast<size_t>(w)] = std::make_unique<WhiskerInverse>(calibration, geometry, hall, options.inverse);
  }

  // In fast mode a still mast repeats its reading (no frozen check) and the
  // healthy residual is about five times the 12-bit one.
  SensorHealthOptions health;
  health.clip_lsb = static_cast<int>(std::lround(hall.linear_range_mT / hall.lsb_mT));
  health.detect_frozen = !hall.fast_8bit_readout;
  if (hall.fast_8bit_readout) health.implausible_residual_mT *= 2.0;
  std::vector<SensorHealthMonitor> monitors(kNumWhiskers, SensorHealthMonitor(health));
  SensorFaultInjector injector(options.faults, health.clip_lsb);

  const Track track = MakeTrack(TrackOptionsOfDataset(header));

  FrameSpool frame_poses("frame poses");
  RecordSpool<double> tip_errors_m("tip errors");
  int64_t last_stamp_ns = 0;
  std::vector<SimFrame> rest_frames;
  std::vector<bool> rest_frame_dropped;
  ReplayResult result;
  auto process = [&](const SimFrame& frame, bool hall_dropped) {
    EstimatorFrame input;
    input.stamp_ns = frame.stamp_ns;
    input.T_odom_robot = frame.T_odom_robot;
    input.gyro_radps = frame.gyro_radps;
    input.accel_mps2 = frame.accel_mps2;
    for (int w = 0; w < kNumWhiskers && !hall_dropped; ++w) {
      const WhiskerInverse* unit = inverse[static_cast<size_t>(w)].get();
      if (unit == nullptr) continue;
      SensorHealthMonitor& monitor = monitors[static_cast<size_t>(w)];
      const std::array<int16_t, 3>& reading = frame.hall_lsb[static_cast<size_t>(w)];
      using Verdict = SensorHealthMonitor::Verdict;
      if (options.detect_faults && monitor.Observe(frame.stamp_ns, reading) != Verdict::kPlausible) continue;
      const WhiskerInverse::Deflection d = unit->Invert(reading);
      if (options.detect_faults &&
          monitor.ObserveResidual(frame.stamp_ns, d.residual_norm_mT) != Verdict::kPlausible) {
        continue;
      }
      input.readings.push_back(NormaliseReading(w, reading, hall));
      if (!d.contact) continue;
      const Eigen::Vector3d tip = TipRobot(header.mounts[static_cast<size_t>(w)], d.mast_dir_whisker);
      input.contacts.push_back({w, tip});
      if (frame.in_contact[static_cast<size_t>(w)]) {
        tip_errors_m.Append((tip - frame.tip_robot_m[static_cast<size_t>(w)]).norm());
      }
    }
    const auto process_start = std::chrono::steady_clock::now();
    const Eigen::Isometry3d T_world_robot = estimator->Process(input);
    result.estimator_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - process_start).count();
    frame_poses.Append({frame.stamp_ns, ToPoseRecord(frame.T_world_robot), ToPoseRecord(frame.T_odom_robot),
                        ToPoseRecord(T_world_robot)});
    last_stamp_ns = frame.stamp_ns;
    if (on_progress && frame.stamp_ns % 1000000000 == 0) on_progress(frame.stamp_ns * 1e-9 / track.duration_s());
  };
  const uint64_t frames = reader.ForEachFrame([&](const SimFrame& recorded) {
    SimFrame frame = recorded;
    const bool hall_dropped = !injector.Apply(frame.stamp_ns, &frame.hall_lsb);
    result.dropped_frames += hall_dropped;
    if (rest_frames.size() < static_cast<size_t>(options.zeroing_frames)) {
      rest_frames.push_back(frame);
      rest_frame_dropped.push_back(hall_dropped);
      if (rest_frames.size() < static_cast<size_t>(options.zeroing_frames)) return;
      for (int w = 0; w < kNumWhiskers; ++w) {
        if (inverse[static_cast<size_t>(w)] == nullptr) continue;
        std::vector<std::array<int16_t, 3>> readings;
        for (size_t i = 0; i < rest_frames.size(); ++i) {
          if (!rest_frame_dropped[i]) readings.push_back(rest_frames[i].hall_lsb[static_cast<size_t>(w)]);
        }
        if (readings.empty()) {
          throw std::runtime_error("every one of the " + std::to_string(rest_frames.size()) +
                                   " zeroing frames was dropped; nothing to zero the whiskers on");
        }
        inverse[static_cast<size_t>(w)]->ZeroAtRest(readings);
      }
      for (size_t i = 0; i < rest_frames.size(); ++i) process(rest_frames[i], rest_frame_dropped[i]);
      return;
    }
    process(frame, hall_dropped);
  });
  if (frames < static_cast<uint64_t>(options.zeroing_frames)) {
    throw std::runtime_error("dataset '" + dataset_path + "' has " + std::to_string(frames) +
                             " frames; a replay needs at least " + std::to_string(options.zeroing_frames));
  }

  // A pose graph revises the past: score the final trajectory it ends with.
  {
    FrameSpool optimised("optimised frame poses");
    FrameSpool::Reader recorded = frame_poses.Read();
    // The estimator's time includes the spool writes its poses go to here.
    const auto finish_start = std::chrono::steady_clock::now();
    const bool revised = estimator->VisitOptimisedTrajectory([&](const Eigen::Isometry3d& T_world_robot) {
      FramePoses f;
      if (!recorded.Next(&f)) {
        throw std::logic_error("estimator '" + estimator->name() + "' returned more optimised poses than the " +
                               std::to_string(frame_poses.size()) + " frames");
      }
      f.estimate = ToPoseRecord(T_world_robot);
      optimised.Append(f);
    });
    result.estimator_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - finish_start).count();
    if (revised) {
      if (optimised.size() != frame_poses.size()) {
        throw std::logic_error("estimator '" + estimator->name() + "' returned " + std::to_string(optimised.size()) +
                               " optimised poses for " + std::to_string(frame_poses.size()) + " frames");
      }
      frame_poses = std::move(optimised);
    }
  }
  if (result.estimator_seconds > 0) result.estimator_frames_per_s = static_cast<double>(frames) / result.estimator_seconds;
  const LoopClosureCounts closures =
      ScoreLoopClosures(estimator->AcceptedLoopClosures(), estimator->RejectedLoopClosures(), frame_poses);

  // Loop ends: the start of the next loop; the last loop ends with the data
  // (which may stop early, simulate --duration).
  const double last_stamp_s = StampSeconds(last_stamp_ns);
  std::vector<double> loop_ends_s;
  for (size_t k = 1; k < track.loop_start_s().size(); ++k) {
    if (track.loop_start_s()[k] < last_stamp_s) loop_ends_s.push_back(track.loop_start_s()[k]);
  }
  loop_ends_s.push_back(last_stamp_s);

  const SpooledPairs odometry(frame_poses, Path::kOdometry), estimate(frame_poses, Path::kEstimate);
  result.odometry_per_loop = ComputeThesisErrorsPerLoop(odometry, loop_ends_s);
  result.estimate_per_loop = ComputeThesisErrorsPerLoop(estimate, loop_ends_s);
  if (tip_errors_m.size() > 0) {
    result.tip_error = ComputeStreamedErrorStatistics(
        [&tip_errors_m](const std::function<void(double)>& visit) { tip_errors_m.ForEach(visit); });
  }
  const std::vector<Eigen::Vector3d> map = estimator->Map();
  result.map_points = map.size();

  ApeOptions se2;
  se2.alignment = Alignment::kSe2;
  nlohmann::json& j = result.json;
  j["whiskerbench_version"] = WHISKERBENCH_VERSION;
  j["dataset"] = {{"path", dataset_path},        {"sha256", Sha256OfFile(dataset_path)},
                  {"seed", header.seed},         {"track", header.track},
                  {"loops", header.loops},       {"library", header.library},
                  {"sensor_rate_hz", header.sensor_rate_hz}};
  j["configuration"] = options.configuration;
  j["enabled_whiskers"] = static_cast<int>(mask.count());
  j["estimator"] = estimator->name();
  j["estimator_parameters"] = estimator->Parameters();
  j["estimator_overrides"] = options.estimator_parameters;
  j["build_id"] = ProgramBuildId();
  j["parameters"] = {{"map_voxel_size_m", options.map_voxel_size_m},
                     {"zeroing_frames", options.zeroing_frames},
                     {"contact_threshold_sigmas", options.inverse.contact_threshold_sigmas}};
  j["frames"] = static_cast<int64_t>(frames);
  for (size_t k = 0; k < loop_ends_s.size(); ++k) {
    const LoopErrors& o = result.odometry_per_loop[k];
    const LoopErrors& e = result.estimate_per_loop[k];
    j["per_loop"].push_back({{"loop", k + 1},
                             {"end_s", o.end_stamp_s},
                             {"odometry", ThesisErrorsJson(o.up_to_loop_end)},
                             {"estimate", ThesisErrorsJson(e.up_to_loop_end)},
                             {"odometry_loop_only", ThesisErrorsJson(o.loop_only)},
                             {"estimate_loop_only", ThesisErrorsJson(e.loop_only)},
                             {"difference_pct", ImprovementOverOdometryPercent(o.up_to_loop_end.rmse_m,
                                                                               e.up_to_loop_end.rmse_m)}});
  }
  j["odom_rmse_m"] = result.odometry_per_loop.back().up_to_loop_end.rmse_m;
  j["est_rmse_m"] = result.estimate_per_loop.back().up_to_loop_end.rmse_m;
  j["difference_pct"] = j["per_loop"].back()["difference_pct"];
  j["ape"] = {{"odometry", StatsJson(ComputeApe(odometry).stats)},
              {"estimate", StatsJson(ComputeApe(estimate).stats)},
              {"estimate_se2_aligned", StatsJson(ComputeApe(estimate, se2).stats)}};
  j["rpe"] = {{"odometry", StatsJson(ComputeRpe(odometry).stats)},
              {"estimate", StatsJson(ComputeRpe(estimate).stats)}};
  j["loop_closures"] = {{"accepted", closures.accepted},
                        {"rejected", closures.rejected},
                        {"false", closures.false_accepted},
                        {"each", closures.each},
                        {"false_if_beyond", {{"translation_m", kFalseLoopTranslation_m},
                                             {"rotation_deg", kFalseLoopRotation_deg}}}};
  j["estimator_statistics"] = estimator->Statistics();
  nlohmann::json injected = nlohmann::json::array();
  for (const SensorFault& f : options.faults.faults) {
    injected.push_back({{"kind", SensorFaultKindName(f.kind)},
                        {f.kind == SensorFaultKind::kArrayLost ? "array" : "whisker", f.target},
                        {"start_s", f.start_s}});
  }
  nlohmann::json detected = nlohmann::json::array();
  int64_t excluded_total = 0;
  for (int w = 0; w < kNumWhiskers; ++w) {
    const SensorHealthMonitor& m = monitors[static_cast<size_t>(w)];
    if (m.excluded_readings() == 0 && m.declarations().empty()) continue;
    nlohmann::json declarations = nlohmann::json::array();
    for (const SensorHealthMonitor::Declaration& d : m.declarations()) {
      declarations.push_back({{"kind", d.kind}, {"stamp_s", static_cast<double>(d.stamp_ns) * 1e-9}});
    }
    detected.push_back({{"whisker", w}, {"declared", declarations}, {"excluded_readings", m.excluded_readings()}});
    excluded_total += m.excluded_readings();
    if (!m.declarations().empty()) result.fault_declarations[w] = m.declarations();
    result.excluded_readings[w] = m.excluded_readings();
  }
  j["sensor_faults"] = {{"injected", injected},
                        {"dropped_frame_fraction", options.faults.dropped_frame_fraction},
                        {"dropped_frames", result.dropped_frames},
                        {"detection", options.detect_faults},
                        {"per_whisker", detected},
                        {"excluded_readings", excluded_total}};
  j["tip_error"] = StatsJson(result.tip_error);
  j["map_points"] = result.map_points;

  WriteTum(output_dir + "/groundtruth.tum", SpooledPath(frame_poses, Path::kGroundTruth), "ground truth, world frame");
  WriteTum(output_dir + "/odom.tum", SpooledPath(frame_poses, Path::kOdometry),
           "odometry, odom frame (= world at the start)");
  WriteTum(output_dir + "/estimate.tum", SpooledPath(frame_poses, Path::kEstimate),
           "estimate of '" + estimator->name() + "', world frame");
  WriteFileAtomically(output_dir + "/map.pcd", EncodePcd(map));
  WriteFileAtomically(output_dir + "/summary.md",
                      SummaryMarkdown(j, result.odometry_per_loop, result.estimate_per_loop));
  // Last: a result.json means every output of the run is complete (the study's cache relies on it).
  WriteFileAtomically(output_dir + "/result.json", j.dump(2) + "\n");
  if (on_progress) on_progress(1.0);
  return result;
}

}  // namespace wb
