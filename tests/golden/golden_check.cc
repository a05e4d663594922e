// One golden case: replay a recorded dataset, then hold the result against the
// goldens in golden/data/<case>/ (the SLAM issue's guards; images compared as in [open3d: GaussianSplatRender.cpp]):
//   (a) the estimate equals the golden trajectory within 1e-6 m per stored pose,
//   (b) the final-loop RMSE is not above the golden RMSE by more than 2 %,
//   (c) the snapshot matches the golden image by decoded pixels (per-channel
//       tolerance, small budget of differing pixels; never PNG bytes).
// On failure it writes actual, expected and diff images into the output folder
// and names them (ctest attaches them). With WHISKERBENCH_UPDATE_GOLDEN=1 it
// rewrites the goldens instead, and refuses when CI is set.
// --prove-guards runs the case against perturbed goldens and fails unless each
// of (a), (b) and (c) fails and the diff image marks the perturbed pixels.
// --min-closures N and --min-merged N make the case fail unless the run
// accepted at least N loop closures and merged at least N revisits: a golden
// that guards loop closure must not pass by quietly falling back to odometry.
//
// golden_check CASE DATASET CONFIG ESTIMATOR GOLDEN_DIR OUT_DIR [--prove-guards]
//              [--min-closures N] [--min-merged N]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "golden/image_compare.h"
#include "golden/png_io.h"
#include "golden/renderer.h"
#include "common/file_util.h"
#include "replay/replay_run.h"
#include "replay/run_snapshot.h"
#include "io/trajectory.h"

namespace wb {
namespace {

// Goldens keep every 10th pose (10 Hz): the whole set stays under 5 MB, and a
// change anywhere in the run moves the poses after it.
constexpr size_t kGoldenPoseStride = 10;
constexpr double kPoseTolerance_m = 1e-6;
constexpr double kRmseTolerance = 0.02;
// Snapshots: small, so that the set stays small; 1-3 LSB moves between CPU
// feature sets are absorbed by the tolerance, a few edge pixels by the budget.
constexpr int kSnapshotWidthPx = 1000;
constexpr int kSnapshotHeightPx = 700;
const ImageCompareOptions kImageCompare{/*channel_tolerance=*/3, /*max_differing_pixels=*/40};

struct Actual {
  Trajectory trajectory;  // subsampled
  double est_rmse_m = 0.0;
  nlohmann::json metrics;
  Image snapshot;
};

// What the run must have done for the case to guard its path at all.
struct Requirements {
  int min_closures = 0;
  int min_merged = 0;
};

struct Golden {
  Trajectory trajectory;
  double est_rmse_m = 0.0;
  Image snapshot;
};

Trajectory Subsample(const Trajectory& full) {
  Trajectory out;
  for (size_t i = 0; i < full.size(); i += kGoldenPoseStride) out.push_back(full[i]);
  return out;
}

Actual Regenerate(const std::string& dataset, const std::string& config, const std::string& estimator,
                  const std::string& out_dir) {
  ReplayOptions options;
  options.configuration = config;
  options.estimator = estimator;
  const std::string run_dir = out_dir + "/run";
  const nlohmann::json result = ToJson(RunReplay(dataset, options, run_dir).run);
  Actual actual;
  actual.trajectory = Subsample(ReadTum(run_dir + "/estimate.tum"));
  actual.est_rmse_m = result["est_rmse_m"];
  actual.metrics = {{"est_rmse_m", result["est_rmse_m"]},
                    {"odom_rmse_m", result["odom_rmse_m"]},
                    {"difference_pct", result["difference_pct"]},
                    {"per_loop", result["per_loop"]},
                    {"loop_closures", result["loop_closures"]},
                    {"map_points", result["map_points"]},
                    {"dataset_sha256", result["dataset"]["sha256"]},
                    {"estimator_parameters", result["estimator_parameters"]},
                    {"estimator_statistics", result["estimator_statistics"]}};
  SnapshotOptions snapshot;
  snapshot.width_px = kSnapshotWidthPx;
  snapshot.height_px = kSnapshotHeightPx;
  actual.snapshot = RenderSnapshot(LoadRunScene(run_dir), snapshot);
  return actual;
}

Golden LoadGolden(const std::string& dir) {
  Golden golden;
  golden.trajectory = ReadTum(dir + "/trajectory.tum");
  const nlohmann::json metrics = nlohmann::json::parse(ReadFileToString(dir + "/metrics.json"));
  golden.est_rmse_m = metrics.at("est_rmse_m");
  golden.snapshot = ReadPng(dir + "/snapshot.png");
  return golden;
}

void UpdateGolden(const Actual& actual, const std::string& dir) {
  MakeDirectories(dir);
  WriteTum(dir + "/trajectory.tum", actual.trajectory, "golden estimate, every 10th pose");
  WriteFileAtomically(dir + "/metrics.json", actual.metrics.dump(2) + "\n");
  WritePng(dir + "/snapshot.png", actual.snapshot);
  const RendererInfo& info = OffscreenRendererInfo();
  const nlohmann::json renderer = {{"renderer", info.renderer}, {"version", info.version},
                                   {"width_px", kSnapshotWidthPx}, {"height_px", kSnapshotHeightPx}};
  WriteFileAtomically(dir + "/renderer.json", renderer.dump(2) + "\n");
}

struct Verdicts {
  std::string trajectory;  // empty: passed
  std::string rmse;
  std::string snapshot;
  ImageCompareResult image;
};

// Empty when the run accepted and merged enough; else what it fell short of.
std::string CheckRequirements(const Actual& actual, const Requirements& required) {
  const int closures = actual.metrics["loop_closures"].value("accepted", 0);
  const int merged = actual.metrics["estimator_statistics"].value("nodes_merged", 0);
  std::ostringstream what;
  if (closures < required.min_closures) {
    what << "the run accepted " << closures << " loop closures, the case needs at least " << required.min_closures;
  } else if (merged < required.min_merged) {
    what << "the run merged " << merged << " revisits, the case needs at least " << required.min_merged;
  }
  return what.str();
}

Verdicts Check(const Actual& actual, const Golden& golden) {
  Verdicts v;
  if (actual.trajectory.size() != golden.trajectory.size()) {
    v.trajectory = "trajectory has " + std::to_string(actual.trajectory.size()) + " stored poses, golden " +
                   std::to_string(golden.trajectory.size());
  } else {
    double worst_m = 0.0;
    size_t worst_i = 0;
    for (size_t i = 0; i < actual.trajectory.size(); ++i) {
      const double d_m = (actual.trajectory[i].T_world_robot.translation() -
                          golden.trajectory[i].T_world_robot.translation()).norm();
      if (d_m > worst_m) worst_m = d_m, worst_i = i;
    }
    if (worst_m > kPoseTolerance_m) {
      std::ostringstream what;
      what << "trajectory differs from the golden by up to " << worst_m << " m (pose " << worst_i << ", t = "
           << actual.trajectory[worst_i].stamp_s << " s); tolerance " << kPoseTolerance_m << " m";
      v.trajectory = what.str();
    }
  }
  if (actual.est_rmse_m > golden.est_rmse_m * (1.0 + kRmseTolerance)) {
    std::ostringstream what;
    what << "RMSE " << actual.est_rmse_m << " m is above the golden " << golden.est_rmse_m << " m by more than "
         << kRmseTolerance * 100 << " %";
    v.rmse = what.str();
  }
  v.image = CompareImages(golden.snapshot, actual.snapshot, kImageCompare);
  if (!v.image.passed) v.snapshot = "snapshot: " + v.image.summary;
  return v;
}

int RunCase(const std::string& name, const Actual& actual, const Golden& golden, const Requirements& required,
            const std::string& out_dir) {
  const Verdicts v = Check(actual, golden);
  const std::string shortfall = CheckRequirements(actual, required);
  int failures = 0;
  for (const std::string* failure : {&v.trajectory, &v.rmse, &v.snapshot, &shortfall}) {
    if (failure->empty()) continue;
    std::fprintf(stderr, "golden %s: FAILED: %s\n", name.c_str(), failure->c_str());
    ++failures;
  }
  if (failures == 0) {
    std::printf("golden %s: trajectory, RMSE (%.4f m, golden %.4f m) and snapshot (%s) match\n", name.c_str(),
                actual.est_rmse_m, golden.est_rmse_m, v.image.summary.c_str());
    return 0;
  }
  WritePng(out_dir + "/actual.png", actual.snapshot);
  WritePng(out_dir + "/expected.png", golden.snapshot);
  if (!v.image.diff.rgba.empty()) WritePng(out_dir + "/diff.png", v.image.diff);
  std::fprintf(stderr,
               "golden %s: images: %s/actual.png, %s/expected.png, %s/diff.png\n"
               "golden %s: if the change is intended: WHISKERBENCH_UPDATE_GOLDEN=1 ctest -L golden "
               "(docs/golden.md)\n",
               name.c_str(), out_dir.c_str(), out_dir.c_str(), out_dir.c_str(), name.c_str());
  return 1;
}

// Each guard must fail on its own perturbation of the golden.
int ProveGuards(const std::string& name, const Actual& actual, const Golden& golden, const std::string& out_dir) {
  int broken = 0;
  Golden shifted = golden;
  shifted.trajectory[shifted.trajectory.size() / 2].T_world_robot.translation().x() += 1e-5;
  const Verdicts a = Check(actual, shifted);
  if (a.trajectory.empty()) ++broken, std::fprintf(stderr, "guard (a) missed a 10 um shift of one pose\n");

  Golden better = golden;
  better.est_rmse_m = actual.est_rmse_m / 1.025;
  const Verdicts b = Check(actual, better);
  if (b.rmse.empty()) ++broken, std::fprintf(stderr, "guard (b) missed an RMSE 2.5 %% above the golden\n");

  Golden painted = golden;
  const int x0 = painted.snapshot.width / 2, y0 = painted.snapshot.height / 2;
  for (int y = y0; y < y0 + 10; ++y) {
    for (int x = x0; x < x0 + 10; ++x) {
      uint8_t* p = &painted.snapshot.rgba[(static_cast<size_t>(y) * painted.snapshot.width + x) * 4];
      p[0] = static_cast<uint8_t>(255 - p[0]);
    }
  }
  const Verdicts c = Check(actual, painted);
  if (c.snapshot.empty()) ++broken, std::fprintf(stderr, "guard (c) missed a painted 10 x 10 px block\n");
  if (!c.image.diff.rgba.empty()) {
    WritePng(out_dir + "/perturbed_diff.png", c.image.diff);
    const uint8_t* p = &c.image.diff.rgba[(static_cast<size_t>(y0 + 5) * c.image.diff.width + x0 + 5) * 4];
    if (!(p[0] == 255 && p[1] == 0 && p[2] == 255)) {
      ++broken, std::fprintf(stderr, "the diff image does not mark the painted block in magenta\n");
    }
  }
  if (broken == 0) {
    std::printf("golden %s: guards (a), (b) and (c) each fail on their perturbed golden; diff: %s/perturbed_diff.png\n",
                name.c_str(), out_dir.c_str());
  }
  return broken == 0 ? 0 : 1;
}

int Main(int argc, char** argv) {
  const char* usage = "usage: golden_check CASE DATASET CONFIG ESTIMATOR GOLDEN_DIR OUT_DIR [--prove-guards] "
                      "[--min-closures N] [--min-merged N]\n";
  if (argc < 7) {
    std::fprintf(stderr, "%s", usage);
    return 2;
  }
  const std::string name = argv[1], dataset = argv[2], config = argv[3], estimator = argv[4];
  const std::string golden_dir = argv[5], out_dir = argv[6];
  bool prove_guards = false;
  Requirements required;
  for (int i = 7; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--prove-guards") {
      prove_guards = true;
    } else if ((flag == "--min-closures" || flag == "--min-merged") && i + 1 < argc) {
      (flag == "--min-closures" ? required.min_closures : required.min_merged) = std::stoi(argv[++i]);
    } else {
      std::fprintf(stderr, "golden_check: unknown argument '%s'\n%s", flag.c_str(), usage);
      return 2;
    }
  }
  const char* update = std::getenv("WHISKERBENCH_UPDATE_GOLDEN");
  const bool updating = update != nullptr && std::string(update) == "1";
  if (updating && std::getenv("CI") != nullptr) {
    std::fprintf(stderr, "golden %s: refusing WHISKERBENCH_UPDATE_GOLDEN=1 with CI set: goldens are updated by a "
                         "person who has looked at the change, never by CI\n", name.c_str());
    return 1;
  }
  std::filesystem::remove_all(out_dir);
  MakeDirectories(out_dir);
  const Actual actual = Regenerate(dataset, config, estimator, out_dir);
  if (updating && !prove_guards) {
    UpdateGolden(actual, golden_dir);
    std::printf("golden %s: updated %s (RMSE %.4f m)\n", name.c_str(), golden_dir.c_str(), actual.est_rmse_m);
    return 0;
  }
  const Golden golden = LoadGolden(golden_dir);
  return prove_guards ? ProveGuards(name, actual, golden, out_dir) : RunCase(name, actual, golden, required, out_dir);
}

}  // namespace
}  // namespace wb

int main(int argc, char** argv) {
  try {
    return wb::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "golden_check: error: %s\n", e.what());
    return 1;
  }
}
