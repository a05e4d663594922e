#include "replay/replay_run.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "common/file_util.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
#include "replay/decoded_recording.h"
#include "replay/frame_poses.h"
#include "replay/run_outputs.h"
#include "replay/run_scoring.h"
#include "replay/sensor_front_end.h"
#include "robot_model/tracks.h"
#include "robot_model/whisker_configurations.h"
#include "slam/estimator.h"
#include "whiskerbench/version.h"

namespace wb {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A pose graph revises the past: the final trajectory it ends with replaces
// the estimates in 'frames'. Adds the time it takes to 'estimator_seconds'.
void ReviseWithOptimisedTrajectory(const Estimator& estimator, FrameSpool& frames, double& estimator_seconds) {
  FrameSpool optimised("optimised frame poses");
  FrameSpool::Reader recorded = frames.Read();
  // The estimator's time includes the spool writes its poses go to here.
  const auto finish_start = std::chrono::steady_clock::now();
  const bool revised = estimator.VisitOptimisedTrajectory([&](const Eigen::Isometry3d& T_world_robot) {
    FramePoses f;
    if (!recorded.Next(&f)) {
      throw std::logic_error("estimator '" + estimator.name() + "' returned more optimised poses than the " +
                             std::to_string(frames.size()) + " frames");
    }
    f.estimate = ToPoseRecord(T_world_robot);
    optimised.Append(f);
  });
  estimator_seconds += SecondsSince(finish_start);
  if (!revised) return;
  if (optimised.size() != frames.size()) {
    throw std::logic_error("estimator '" + estimator.name() + "' returned " + std::to_string(optimised.size()) +
                           " optimised poses for " + std::to_string(frames.size()) + " frames");
  }
  frames = std::move(optimised);
}

// What the run was: the dataset, the configuration, the estimator, the options.
void DescribeRun(const std::string& dataset_path, const std::string& dataset_sha256, const DatasetHeader& header,
                 const ReplayOptions& options, const WhiskerMask& mask, const Estimator& estimator, RunResult& run) {
  run.whiskerbench_version = WHISKERBENCH_VERSION;
  run.dataset = {dataset_path,  dataset_sha256, header.seed,          header.track,
                 header.loops, header.library, header.sensor_rate_hz};
  run.configuration = options.configuration;
  run.enabled_whiskers = static_cast<int>(mask.count());
  run.estimator = estimator.name();
  run.estimator_parameters = estimator.Parameters();
  run.estimator_overrides = options.estimator_parameters;
  run.build_id = ProgramBuildId();
  run.parameters = {options.map_voxel_size_m, options.zeroing_frames, options.inverse.contact_threshold_sigmas};
}

// Where a replay's frames come from: a recording through the sensor front
// end, or a recording decoded once for a study (decoded_recording.h).
class FrameSource {
 public:
  // Gets the ground-truth pose and the estimator's input of each frame in order.
  using Visitor = std::function<void(const Eigen::Isometry3d& T_world_robot, const EstimatorFrame& input)>;
  virtual ~FrameSource() = default;
  virtual const std::string& dataset_path() const = 0;
  virtual const std::string& dataset_sha256() const = 0;
  virtual const DatasetHeader& header() const = 0;
  // Returns the number of recorded frames.
  virtual uint64_t ForEachFrame(const Visitor& visit) = 0;
  // After ForEachFrame:
  virtual const RecordSpool<double>& tip_errors_m() const = 0;
  virtual SensorFaultReport FaultReport() const = 0;
};

class RecordingSource : public FrameSource {
 public:
  RecordingSource(const std::string& path, const WhiskerMask& mask, const ReplayOptions& options)
      : path_(path), reader_(path), front_end_(reader_.header(), mask, options) {}
  const std::string& dataset_path() const override { return path_; }
  const std::string& dataset_sha256() const override {
    if (sha256_.empty()) sha256_ = Sha256OfFile(path_);
    return sha256_;
  }
  const DatasetHeader& header() const override { return reader_.header(); }
  uint64_t ForEachFrame(const Visitor& visit) override {
    const auto pass_on = [&](const SimFrame& frame, const EstimatorFrame& input) { visit(frame.T_world_robot, input); };
    return reader_.ForEachFrame([&](const SimFrame& recorded) { front_end_.Add(recorded, pass_on); });
  }
  const RecordSpool<double>& tip_errors_m() const override { return front_end_.tip_errors_m(); }
  SensorFaultReport FaultReport() const override { return front_end_.FaultReport(); }

 private:
  std::string path_;
  mutable std::string sha256_;
  DatasetReader reader_;
  SensorFrontEnd front_end_;
};

class DecodedSource : public FrameSource {
 public:
  DecodedSource(const DecodedRecording& decoded, const WhiskerMask& mask) : decoded_(decoded), mask_(mask) {}
  const std::string& dataset_path() const override { return decoded_.dataset_path; }
  const std::string& dataset_sha256() const override { return decoded_.dataset_sha256; }
  const DatasetHeader& header() const override { return decoded_.header; }
  uint64_t ForEachFrame(const Visitor& visit) override {
    for (const DecodedFrame& frame : decoded_.frames) visit(frame.T_world_robot, MaskedInput(frame, mask_, &tip_errors_m_));
    return decoded_.frames.size();
  }
  const RecordSpool<double>& tip_errors_m() const override { return tip_errors_m_; }
  SensorFaultReport FaultReport() const override { return MaskedFaultReport(decoded_.fault_report, mask_); }

 private:
  const DecodedRecording& decoded_;
  WhiskerMask mask_;
  RecordSpool<double> tip_errors_m_{"tip errors"};
};

// What the estimator is told before the first frame.
EstimatorSession SessionOf(const DatasetHeader& header, const ReplayOptions& options, const WhiskerMask& mask) {
  EstimatorSession session;
  session.configuration = options.configuration;
  session.frame_rate_hz = header.sensor_rate_hz;
  for (int w : EnabledWhiskers(mask)) {
    const WhiskerMount& mount = header.mounts[static_cast<size_t>(w)];
    session.whiskers.push_back({w, mount.T_robot_whisker, mount.mast_length_m});
  }
  return session;
}

// The estimator over every frame of `source`, scored and written to output_dir.
ReplayResult Replay(FrameSource& source, const ReplayOptions& options, const WhiskerMask& mask, Estimator& estimator,
                    const std::string& output_dir, const std::function<void(double)>& on_progress) {
  const Track track = MakeTrack(TrackOptionsOfDataset(source.header()));
  FrameSpool frame_poses("frame poses");
  int64_t last_stamp_ns = 0;
  ReplayResult result;
  const auto process = [&](const Eigen::Isometry3d& T_world_robot_true, const EstimatorFrame& input) {
    const auto process_start = std::chrono::steady_clock::now();
    const Eigen::Isometry3d T_world_robot = estimator.Process(input);
    result.estimator_seconds += SecondsSince(process_start);
    frame_poses.Append({input.stamp_ns, ToPoseRecord(T_world_robot_true), ToPoseRecord(input.T_odom_robot),
                        ToPoseRecord(T_world_robot)});
    last_stamp_ns = input.stamp_ns;
    if (on_progress && input.stamp_ns % 1000000000 == 0) on_progress(input.stamp_ns * 1e-9 / track.duration_s());
  };
  estimator.Begin(SessionOf(source.header(), options, mask));
  const uint64_t frames = source.ForEachFrame(process);
  estimator.Finish();
  if (frames < static_cast<uint64_t>(options.zeroing_frames)) {
    throw std::runtime_error("dataset '" + source.dataset_path() + "' has " + std::to_string(frames) +
                             " frames; a replay needs at least " + std::to_string(options.zeroing_frames));
  }
  ReviseWithOptimisedTrajectory(estimator, frame_poses, result.estimator_seconds);
  if (result.estimator_seconds > 0) result.estimator_frames_per_s = static_cast<double>(frames) / result.estimator_seconds;

  RunResult& run = result.run;
  run.loop_closures = ScoreLoopClosures(estimator.AcceptedLoopClosures(), estimator.RejectedLoopClosures(), frame_poses);
  run.per_loop = ScoreLoops(frame_poses, LoopEnds(track, StampSeconds(last_stamp_ns)));
  run.tip_error = TipErrorStatistics(source.tip_errors_m());
  const std::vector<Eigen::Vector3d> map = estimator.Map();
  run.map_points = map.size();
  DescribeRun(source.dataset_path(), source.dataset_sha256(), source.header(), options, mask, estimator, run);
  run.frames = static_cast<int64_t>(frames);
  run.ape = ScoreApe(frame_poses);
  run.rpe = ScoreRpe(frame_poses);
  run.estimator_statistics = estimator.Statistics();
  run.sensor_faults = source.FaultReport();

  WriteRunOutputs(output_dir, frame_poses, map, run);
  if (on_progress) on_progress(1.0);
  return result;
}

}  // namespace

ReplayResult RunReplay(const std::string& dataset_path, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("replay: " + why);
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  std::unique_ptr<Estimator> estimator = MakeEstimator(options.estimator, options.map_voxel_size_m, options.estimator_parameters,
                                                          options.exec_reply_timeout_s);
  RecordingSource source(dataset_path, mask, options);
  MakeDirectories(output_dir);
  return Replay(source, options, mask, *estimator, output_dir, on_progress);
}

ReplayResult RunReplay(const DecodedRecording& decoded, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("replay: " + why);
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  why = WhyNotReplayable(decoded, options, mask);
  if (!why.empty()) throw std::invalid_argument("replay of decoded '" + decoded.dataset_path + "': " + why);
  std::unique_ptr<Estimator> estimator = MakeEstimator(options.estimator, options.map_voxel_size_m, options.estimator_parameters,
                                                          options.exec_reply_timeout_s);
  DecodedSource source(decoded, mask);
  MakeDirectories(output_dir);
  return Replay(source, options, mask, *estimator, output_dir, on_progress);
}

}  // namespace wb
