// Writes the input of the metrics cross-check (tests/replay/metrics_crosscheck.py):
//   <dir>/gt.tum         ground truth: 3 loops of a wavy 2 m circle, 20 Hz, 60 s
//   <dir>/est.tum        estimate: the ground truth with a seeded random-walk
//                        drift, a rigid offset (rotation about z and x plus a
//                        translation), jittered stamps (+-3 ms), every 7th pose
//                        missing and poses past the end of the ground truth
//   <dir>/expected.json  what replay/metrics computes from the two files as
//                        ReadTum reads them back: association count, thesis
//                        errors (total and per loop), APE (no alignment,
//                        SE(3), Sim(3), SE(2), xy-projected), RPE.
// The python script recomputes everything with numpy from the TUM files.
//
// Usage: write_metrics_fixture <out_dir> [seed, default 1]

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "replay/metrics.h"
#include "io/trajectory.h"

namespace {

constexpr int kLoops = 3;
constexpr double kLoopDuration_s = 20.0;
constexpr double kRate_hz = 20.0;

wb::Trajectory MakeGroundTruth() {
  wb::Trajectory truth;
  const int n = static_cast<int>(kLoops * kLoopDuration_s * kRate_hz);
  for (int k = 0; k <= n; ++k) {
    const double t_s = k / kRate_hz;
    const double a = 2.0 * M_PI * t_s / kLoopDuration_s;
    const double radius_m = 2.0 + 0.3 * std::sin(3.0 * a);
    wb::StampedPose pose;
    pose.stamp_s = 100.0 + t_s;  // not starting at 0, like a real time base
    pose.T_world_robot.translation() =
        Eigen::Vector3d(radius_m * std::cos(a), radius_m * std::sin(a), 0.05 * std::sin(5.0 * a));
    pose.T_world_robot.linear() =
        Eigen::AngleAxisd(a + M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        Eigen::AngleAxisd(0.03 * std::cos(4.0 * a), Eigen::Vector3d::UnitX()).toRotationMatrix();
    truth.push_back(pose);
  }
  return truth;
}

// std::normal_distribution differs between standard libraries; that is fine
// here because the python side reads the files, not the seed.
wb::Trajectory MakeEstimate(const wb::Trajectory& truth, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step_m(0.0, 0.004);
  std::normal_distribution<double> step_rad(0.0, 0.002);
  std::uniform_real_distribution<double> jitter_s(-0.003, 0.003);
  const Eigen::Isometry3d T_offset = Eigen::Translation3d(0.4, -0.3, 0.05) *
                                     Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX());

  wb::Trajectory estimate;
  Eigen::Vector3d drift_m = Eigen::Vector3d::Zero();
  double drift_yaw_rad = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    drift_m += Eigen::Vector3d(step_m(rng), step_m(rng), 0.1 * step_m(rng));
    drift_yaw_rad += step_rad(rng);
    const double jitter = jitter_s(rng);
    if (i % 7 == 3) continue;
    wb::StampedPose pose;
    pose.stamp_s = truth[i].stamp_s + jitter;
    pose.T_world_robot = T_offset * Eigen::Translation3d(drift_m) *
                         Eigen::AngleAxisd(drift_yaw_rad, Eigen::Vector3d::UnitZ()) *
                         truth[i].T_world_robot;
    estimate.push_back(pose);
  }
  // Poses beyond the ground truth that association must drop.
  for (int k = 1; k <= 5; ++k) {
    wb::StampedPose pose = estimate.back();
    pose.stamp_s += 0.5;
    estimate.push_back(pose);
  }
  return estimate;
}

nlohmann::json StatisticsJson(const wb::ErrorStatistics& s) {
  return {{"rmse", s.rmse_m}, {"mean", s.mean_m}, {"median", s.median_m}, {"std", s.std_m},
          {"min", s.min_m},   {"max", s.max_m},   {"sse", s.sse_m2},      {"count", s.count}};
}

nlohmann::json ThesisJson(const wb::ThesisErrors& e) {
  return {{"rmse", e.rmse_m}, {"centralized_rmse", e.centralized_rmse_m}, {"count", e.count}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s <out_dir> [seed, default 1]\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    const unsigned seed = argc == 3 ? static_cast<unsigned>(std::stoul(argv[2])) : 1u;
    std::filesystem::create_directories(dir);
    const std::string gt_path = (dir / "gt.tum").string();
    const std::string est_path = (dir / "est.tum").string();
    const wb::Trajectory truth = MakeGroundTruth();
    wb::WriteTum(gt_path, truth, "write_metrics_fixture: ground truth");
    wb::WriteTum(est_path, MakeEstimate(truth, seed),
                 "write_metrics_fixture: estimate, seed " + std::to_string(seed));

    // Score what the files hold, as the python script sees it.
    const wb::AssociationOptions association;
    const wb::AssociatedTrajectories pairs =
        wb::AssociateByStamp(wb::ReadTum(gt_path), wb::ReadTum(est_path), association);
    const wb::Trajectory& ref = pairs.reference;
    const wb::Trajectory& est = pairs.estimate;

    std::vector<double> loop_ends_s;
    for (int k = 1; k <= kLoops; ++k)
      loop_ends_s.push_back(truth.front().stamp_s + k * kLoopDuration_s);
    nlohmann::json loops = nlohmann::json::array();
    for (const wb::LoopErrors& loop : wb::ComputeThesisErrorsPerLoop(ref, est, loop_ends_s)) {
      loops.push_back({{"end_stamp_s", loop.end_stamp_s},
                       {"up_to_loop_end", ThesisJson(loop.up_to_loop_end)},
                       {"loop_only", ThesisJson(loop.loop_only)}});
    }

    using wb::Alignment;
    const auto ape = [&](Alignment alignment, bool scale, bool xy) {
      const wb::ApeResult result = wb::ComputeApe(ref, est, {alignment, scale, xy});
      nlohmann::json json = StatisticsJson(result.stats);
      json["scale"] = result.scale;
      return json;
    };
    const auto rpe = [&](int delta, bool all_pairs) {
      return StatisticsJson(wb::ComputeRpe(ref, est, {delta, all_pairs}).stats);
    };

    const nlohmann::json expected = {
        {"association",
         {{"max_time_difference_s", association.max_time_difference_s},
          {"estimate_time_offset_s", association.estimate_time_offset_s},
          {"pairs", ref.size()}}},
        {"thesis", ThesisJson(wb::ComputeThesisErrors(ref, est))},
        {"loop_end_stamps_s", loop_ends_s},
        {"loops", loops},
        {"ape",
         {{"none", ape(Alignment::kNone, false, false)},
          {"none_xy", ape(Alignment::kNone, false, true)},
          {"se3", ape(Alignment::kSe3, false, false)},
          {"sim3", ape(Alignment::kSe3, true, false)},
          {"se2", ape(Alignment::kSe2, false, false)}}},
        {"rpe", {{"delta_1", rpe(1, false)}, {"delta_10_all_pairs", rpe(10, true)}}},
    };
    std::ofstream out(dir / "expected.json");
    out << expected.dump(2) << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + (dir / "expected.json").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_metrics_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
