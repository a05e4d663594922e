#include "replay/replay_run.h"

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>

#include "common/file_util.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
#include "replay/decoded_recording.h"
#include "replay/frame_poses.h"
#include "replay/frame_source.h"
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

// What the run was: the data, the configuration, the estimator, the options.
void DescribeRun(const FrameSource& source, const ReplayOptions& options, const WhiskerMask& mask,
                 const Estimator& estimator, RunResult& run) {
  run.whiskerbench_version = WHISKERBENCH_VERSION;
  run.dataset = source.Provenance();
  run.configuration = options.configuration;
  run.enabled_whiskers = static_cast<int>(mask.count());
  run.estimator = estimator.name();
  run.estimator_parameters = estimator.Parameters();
  run.estimator_overrides = options.estimator_parameters;
  run.build_id = ProgramBuildId();
  run.parameters = {options.map_voxel_size_m, options.zeroing_frames, options.inverse.contact_threshold_sigmas};
  source.Describe(&run);
}

// A whiskerbench dataset's provenance, from its file and header.
DatasetProvenance ProvenanceOf(const std::string& path, const std::string& sha256, const DatasetHeader& header) {
  return {path, sha256, header.seed, header.track, header.loops, header.library, header.sensor_rate_hz};
}

// What a dataset's sources share: the header's mounts and rate, the loops of its track.
class DatasetSource : public FrameSource {
 public:
  const std::array<WhiskerMount, kNumWhiskers>& mounts() const override { return header().mounts; }
  double frame_rate_hz() const override { return header().sensor_rate_hz; }
  double duration_s() const override { return track().duration_s(); }
  std::vector<double> LoopEnds(double last_stamp_s) const override { return wb::LoopEnds(track(), last_stamp_s); }

 protected:
  virtual const DatasetHeader& header() const = 0;

 private:
  const Track& track() const {
    if (!track_) track_ = MakeTrack(TrackOptionsOfDataset(header()));
    return *track_;
  }
  mutable std::optional<Track> track_;
};

class RecordingSource : public DatasetSource {
 public:
  RecordingSource(const std::string& path, const WhiskerMask& mask, const ReplayOptions& options)
      : path_(path), reader_(path), front_end_(reader_.header(), mask, options) {}
  const std::string& dataset_path() const override { return path_; }
  DatasetProvenance Provenance() const override {
    if (sha256_.empty()) sha256_ = Sha256OfFile(path_);
    return ProvenanceOf(path_, sha256_, header());
  }
  uint64_t ForEachFrame(const Visitor& visit) override {
    const auto pass_on = [&](const SimFrame& frame, const EstimatorFrame& input) { visit(frame.T_world_robot, input); };
    return reader_.ForEachFrame([&](const SimFrame& recorded) { front_end_.Add(recorded, pass_on); });
  }
  const RecordSpool<double>& tip_errors_m() const override { return front_end_.tip_errors_m(); }
  SensorFaultReport FaultReport() const override { return front_end_.FaultReport(); }

 protected:
  const DatasetHeader& header() const override { return reader_.header(); }

 private:
  std::string path_;
  mutable std::string sha256_;
  DatasetReader reader_;
  SensorFrontEnd front_end_;
};

class DecodedSource : public DatasetSource {
 public:
  DecodedSource(const DecodedRecording& decoded, const WhiskerMask& mask) : decoded_(decoded), mask_(mask) {}
  const std::string& dataset_path() const override { return decoded_.dataset_path; }
  DatasetProvenance Provenance() const override {
    return ProvenanceOf(decoded_.dataset_path, decoded_.dataset_sha256, decoded_.header);
  }
  uint64_t ForEachFrame(const Visitor& visit) override {
    for (const DecodedFrame& frame : decoded_.frames) visit(frame.T_world_robot, MaskedInput(frame, mask_, &tip_errors_m_));
    return decoded_.frames.size();
  }
  const RecordSpool<double>& tip_errors_m() const override { return tip_errors_m_; }
  SensorFaultReport FaultReport() const override { return MaskedFaultReport(decoded_.fault_report, mask_); }

 protected:
  const DatasetHeader& header() const override { return decoded_.header; }

 private:
  const DecodedRecording& decoded_;
  WhiskerMask mask_;
  RecordSpool<double> tip_errors_m_{"tip errors"};
};

// What the estimator is told before the first frame.
EstimatorSession SessionOf(const FrameSource& source, const ReplayOptions& options, const WhiskerMask& mask) {
  EstimatorSession session;
  session.configuration = options.configuration;
  session.frame_rate_hz = source.frame_rate_hz();
  for (int w : EnabledWhiskers(mask)) {
    const WhiskerMount& mount = source.mounts()[static_cast<size_t>(w)];
    session.whiskers.push_back({w, mount.T_robot_whisker, mount.mast_length_m});
  }
  return session;
}

// The metrics of the run against the ground truth in `frame_poses`.
void ScoreRun(const FrameSource& source, const Estimator& estimator, const FrameSpool& frame_poses,
              int64_t last_stamp_ns, RunResult& run) {
  run.loop_closures = ScoreLoopClosures(estimator.AcceptedLoopClosures(), estimator.RejectedLoopClosures(), frame_poses);
  run.revisit_merges = ScoreLoopClosures(estimator.RevisitMerges(), 0, frame_poses);
  run.per_loop = ScoreLoops(frame_poses, source.LoopEnds(StampSeconds(last_stamp_ns)));
  run.tip_error = TipErrorStatistics(source.tip_errors_m());
  run.ape = ScoreApe(frame_poses);
  run.rpe = ScoreRpe(frame_poses);
}

// The estimator over every frame of `source`, scored and written to output_dir.
ReplayResult Replay(FrameSource& source, const ReplayOptions& options, const WhiskerMask& mask, Estimator& estimator,
                    const std::string& output_dir, const std::function<void(double)>& on_progress) {
  FrameSpool frame_poses("frame poses");
  int64_t first_stamp_ns = 0, last_stamp_ns = 0, next_progress_ns = 0;
  ReplayResult result;
  const auto process = [&](const Eigen::Isometry3d& T_world_robot_true, const EstimatorFrame& input) {
    const auto process_start = std::chrono::steady_clock::now();
    const Eigen::Isometry3d T_world_robot = estimator.Process(input);
    result.estimator_seconds += SecondsSince(process_start);
    frame_poses.Append({input.stamp_ns, ToPoseRecord(T_world_robot_true), ToPoseRecord(input.T_odom_robot),
                        ToPoseRecord(T_world_robot)});
    if (frame_poses.size() == 1) first_stamp_ns = next_progress_ns = input.stamp_ns;
    last_stamp_ns = input.stamp_ns;
    if (on_progress && input.stamp_ns >= next_progress_ns) {
      on_progress((input.stamp_ns - first_stamp_ns) * 1e-9 / source.duration_s());
      next_progress_ns += 1'000'000'000;
    }
  };
  estimator.Begin(SessionOf(source, options, mask));
  const uint64_t frames = source.ForEachFrame(process);
  estimator.Finish();
  if (frames < static_cast<uint64_t>(options.zeroing_frames)) {
    throw std::runtime_error("dataset '" + source.dataset_path() + "' has " + std::to_string(frames) +
                             " frames; a replay needs at least " + std::to_string(options.zeroing_frames));
  }
  ReviseWithOptimisedTrajectory(estimator, frame_poses, result.estimator_seconds);
  if (result.estimator_seconds > 0) result.estimator_frames_per_s = static_cast<double>(frames) / result.estimator_seconds;

  RunResult& run = result.run;
  run.scored = source.has_ground_truth();
  if (run.scored) {
    ScoreRun(source, estimator, frame_poses, last_stamp_ns, run);
  } else {
    run.loop_closures.accepted = static_cast<int>(estimator.AcceptedLoopClosures().size());
    run.loop_closures.rejected = estimator.RejectedLoopClosures();
  }
  const std::vector<Eigen::Vector3d> map = estimator.Map();
  run.map_points = map.size();
  DescribeRun(source, options, mask, estimator, run);
  run.frames = static_cast<int64_t>(frames);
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

ReplayResult RunBagReplay(const std::string& bag_path, const Rm3BagReplayOptions& bag, const ReplayOptions& options,
                          const std::string& output_dir, const std::function<void(double)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("replay: " + why);
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  std::unique_ptr<Estimator> estimator = MakeEstimator(options.estimator, options.map_voxel_size_m, options.estimator_parameters,
                                                          options.exec_reply_timeout_s);
  Rm3BagSource source(bag_path, bag, mask, options);
  MakeDirectories(output_dir);
  return Replay(source, options, mask, *estimator, output_dir, on_progress);
}

}  // namespace wb
