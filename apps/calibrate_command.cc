#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "study/place_calibration.h"

namespace wb {

namespace {

struct CalibrateArgs {
  std::string dataset;
  std::string output_dir;
  PlaceCalibrationOptions options;
};

void RunCalibrate(CalibrateArgs& args) {
  const std::string output_dir = args.output_dir.empty() ? args.dataset + ".calibration" : args.output_dir;
  const PlaceCalibrationResult r = CalibratePlace(args.dataset, args.options, output_dir);
  const SpinCalibration& c = r.calibration;
  std::printf("dataset      %s\n", args.dataset.c_str());
  std::printf("templates    %zu of %s, %d-frame windows, from the start of the turning at %.2f s\n",
              c.min_score.size(), args.options.configuration.c_str(), args.options.templates.window_frames,
              r.turn_start_s);
  auto turn_end = [&](const char* which, int index, double true_deg) {
    if (index < 0) {
      std::printf("%-12s not found\n", which);
      return;
    }
    std::printf("%-12s at %.2f s, template %d (the robot had really turned %.1f deg)\n", which,
                r.template_time_s[static_cast<size_t>(index)], index, true_deg);
  };
  turn_end("first turn", c.first_turn_end, r.first_turn_end_true_deg);
  turn_end("second turn", c.second_turn_end, r.second_turn_end_true_deg);
  const SpinThreshold& t = c.threshold;
  std::printf("threshold    %.5g (eq. 4: the largest minimum score of the familiar turn)\n", t.s_thresh);
  std::printf("confidence   %.3g (eq. 5; MinN %.5g, MaxF %.5g, MinF %.5g)\n", t.confidence, t.min_novel,
              t.max_familiar, t.min_familiar);
  if (c.failed) {
    std::printf("verdict      FAILED: %s; calibrate elsewhere\n",
                c.reason.empty() ? "confidence below 1" : c.reason.c_str());
  } else {
    std::printf("verdict      usable (confidence at least 1)\n");
  }
  std::printf("outputs      %s/calibration.json, scores.csv, scores.png\n", output_dir.c_str());
}

}  // namespace

void AddCalibrateCommand(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the place recognition threshold on a recording of two turns on the spot (simulate --place): "
      "threshold, confidence, the turn ends found, and the difference-score curve (CSV, PNG)");
  cmd->add_option("dataset", args->dataset, "Dataset (.mcap) of a calibration spin")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output_dir, "Folder for calibration.json, scores.csv, scores.png "
                                                   "(default: DATASET.calibration)");
  cmd->add_option("--config", args->options.configuration,
                  "Whisker configuration whose readings make the templates (N1..N8, S1..S8 or custom:<list>)")
      ->capture_default_str();
  cmd->add_option("--window", args->options.templates.window_frames, "Frames per super template")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--min-gap", args->options.spin.min_gap,
                  "Most recent templates a template is not compared with (consecutive ones look alike)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--k1", args->options.spin.k1, "Filter coefficient of the turn detector (paper eq. 9)")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  cmd->callback([args] { RunCalibrate(*args); });
}

}  // namespace wb
