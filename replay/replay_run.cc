#include "replay/replay_run.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "common/file_util.h"
#include "io/dataset_reader.h"
#include "replay/dataset_parameters.h"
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
void DescribeRun(const std::string& dataset_path, const DatasetHeader& header, const ReplayOptions& options,
                 const WhiskerMask& mask, const Estimator& estimator, RunResult& run) {
  run.whiskerbench_version = WHISKERBENCH_VERSION;
  run.dataset = {dataset_path,  Sha256OfFile(dataset_path), header.seed,          header.track,
                 header.loops, header.library,             header.sensor_rate_hz};
  run.configuration = options.configuration;
  run.enabled_whiskers = static_cast<int>(mask.count());
  run.estimator = estimator.name();
  run.estimator_parameters = estimator.Parameters();
  run.estimator_overrides = options.estimator_parameters;
  run.build_id = ProgramBuildId();
  run.parameters = {options.map_voxel_size_m, options.zeroing_frames, options.inverse.contact_threshold_sigmas};
}

}  // namespace

ReplayResult RunReplay(const std::string& dataset_path, const ReplayOptions& options, const std::string& output_dir,
                       const std::function<void(double)>& on_progress) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("replay: " + why);
  const WhiskerMask mask = ParseWhiskerConfiguration(options.configuration);
  std::unique_ptr<Estimator> estimator = MakeEstimator(options.estimator, options.map_voxel_size_m, options.estimator_parameters);
  const DatasetReader reader(dataset_path);
  const DatasetHeader& header = reader.header();
  MakeDirectories(output_dir);
  SensorFrontEnd front_end(header, mask, options);
  const Track track = MakeTrack(TrackOptionsOfDataset(header));

  FrameSpool frame_poses("frame poses");
  int64_t last_stamp_ns = 0;
  ReplayResult result;
  const auto process = [&](const SimFrame& frame, const EstimatorFrame& input) {
    const auto process_start = std::chrono::steady_clock::now();
    const Eigen::Isometry3d T_world_robot = estimator->Process(input);
    result.estimator_seconds += SecondsSince(process_start);
    frame_poses.Append({frame.stamp_ns, ToPoseRecord(frame.T_world_robot), ToPoseRecord(frame.T_odom_robot),
                        ToPoseRecord(T_world_robot)});
    last_stamp_ns = frame.stamp_ns;
    if (on_progress && frame.stamp_ns % 1000000000 == 0) on_progress(frame.stamp_ns * 1e-9 / track.duration_s());
  };
  const uint64_t frames = reader.ForEachFrame([&](const SimFrame& recorded) { front_end.Add(recorded, process); });
  if (frames < static_cast<uint64_t>(options.zeroing_frames)) {
    throw std::runtime_error("dataset '" + dataset_path + "' has " + std::to_string(frames) +
                             " frames; a replay needs at least " + std::to_string(options.zeroing_frames));
  }
  ReviseWithOptimisedTrajectory(*estimator, frame_poses, result.estimator_seconds);
  if (result.estimator_seconds > 0) result.estimator_frames_per_s = static_cast<double>(frames) / result.estimator_seconds;

  RunResult& run = result.run;
  run.loop_closures = ScoreLoopClosures(estimator->AcceptedLoopClosures(), estimator->RejectedLoopClosures(), frame_poses);
  run.per_loop = ScoreLoops(frame_poses, LoopEnds(track, StampSeconds(last_stamp_ns)));
  run.tip_error = TipErrorStatistics(front_end.tip_errors_m());
  const std::vector<Eigen::Vector3d> map = estimator->Map();
  run.map_points = map.size();
  DescribeRun(dataset_path, header, options, mask, *estimator, run);
  run.frames = static_cast<int64_t>(frames);
  run.ape = ScoreApe(frame_poses);
  run.rpe = ScoreRpe(frame_poses);
  run.estimator_statistics = estimator->Statistics();
  run.sensor_faults = front_end.FaultReport();

  WriteRunOutputs(output_dir, frame_poses, map, run);
  if (on_progress) on_progress(1.0);
  return result;
}

}  // namespace wb
