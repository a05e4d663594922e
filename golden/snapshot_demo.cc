// Renders a synthetic snapshot, a loop-error chart and a curve chart to PNG files,
// for looking at the renderer's output: wb_snapshot_demo [output directory,
// default /tmp].

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "golden/chart.h"
#include "golden/curve_chart.h"
#include "golden/png_io.h"
#include "golden/renderer.h"
#include "golden/snapshot.h"

namespace {

// A 6 m x 4 m arena: walls rising from 0.1 m (south) to 0.6 m (north), a few
// boulders, a circle of 1.5 m radius as ground truth, a drifting odometry and an
// estimate close to the truth.
wb::SnapshotScene MakeScene() {
  wb::SnapshotScene scene;
  scene.title = "Synthetic arena, circle track";
  for (int i = 0; i <= 240; ++i) {
    const double x = -3.0 + 6.0 * i / 240.0;
    for (const double y : {-2.0, 2.0}) {
      for (int k = 0; k < 3; ++k) {
        scene.map_points_m.emplace_back(x, y, 0.1 + 0.125 * (y + 2.0) + 0.03 * k);
      }
    }
  }
  for (int i = 0; i <= 160; ++i) {
    const double y = -2.0 + 4.0 * i / 160.0;
    for (const double x : {-3.0, 3.0}) {
      scene.map_points_m.emplace_back(x, y, 0.1 + 0.125 * (y + 2.0));
    }
  }
  for (int b = 0; b < 3; ++b) {
    const double cx = -1.6 + 1.6 * b;
    const double cy = 0.4 * b - 1.2;
    for (int k = 0; k < 60; ++k) {
      const double a = 2.0 * M_PI * k / 60.0;
      scene.map_points_m.emplace_back(cx + 0.25 * std::cos(a), cy + 0.2 * std::sin(a),
                                      0.05 + 0.1 * b);
    }
  }
  wb::SnapshotScene::Path truth{"ground truth", {30, 30, 30}, {}};
  wb::SnapshotScene::Path odometry{"odometry", {150, 60, 170}, {}};
  wb::SnapshotScene::Path estimate{"SLAM estimate", {0, 110, 220}, {}};
  for (int i = 0; i <= 900; ++i) {
    const double a = 2.0 * M_PI * 3.0 * i / 900.0;
    const double drift = 1.0 + 0.04 * a / (2.0 * M_PI);
    truth.points_m.emplace_back(1.5 * std::sin(a), -1.5 * std::cos(a), 0.0);
    odometry.points_m.emplace_back(1.5 * drift * std::sin(a + 0.02 * a), -1.5 * std::cos(a), 0.0);
    estimate.points_m.emplace_back(1.5 * std::sin(a) + 0.03 * std::sin(3 * a),
                                   -1.5 * std::cos(a) + 0.02, 0.0);
  }
  scene.paths = {truth, odometry, estimate};
  return scene;
}

// A calibration on the spot as in the paper's Fig. 12: two turns of 60 s at 10 Hz,
// high difference scores over the novel first turn, low ones over the familiar
// second turn with a spike (someone walking past), the threshold at the familiar
// turn's maximum. Deterministic "noise" from sines.
std::vector<wb::CurveSeries> MakeCalibration(wb::CurveChartOptions* options) {
  wb::CurveSeries score{"min. difference score", {0, 110, 220}, {}};
  constexpr int kFramesPerTurn = 600;
  double familiar_max = 0.0;
  for (int i = 0; i < 2 * kFramesPerTurn; ++i) {
    const double noise = 0.5 + 0.25 * std::sin(i * 1.7) + 0.25 * std::sin(i * 0.31 + 1.0);
    double d = i < kFramesPerTurn ? 0.06 + 0.05 * noise : 0.012 + 0.01 * noise;
    if (i >= 900 && i < 915) d += 0.03 * std::sin(M_PI * (i - 900) / 15.0);
    if (i >= kFramesPerTurn) familiar_max = std::max(familiar_max, d);
    score.y.push_back(i == 450 ? std::nan("") : d);  // a dropped frame
  }
  options->title = "Calibration on the spot: difference scores";
  options->x_step = 0.1;
  options->horizontal_lines = {{"threshold", familiar_max, {220, 60, 40}}};
  options->vertical_lines = {{"turn end", 60.0, {90, 90, 90}}};
  options->bands = {{"novel turn", 0.0, 60.0, {255, 240, 220}},
                    {"familiar turn", 60.0, 120.0, {225, 240, 225}}};
  return {score};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string directory = argc > 1 ? argv[1] : "/tmp";
  try {
    const wb::SnapshotScene scene = MakeScene();
    wb::SnapshotOptions options;
    const std::string top = directory + "/wb_snapshot_top.png";
    wb::WritePng(top, wb::RenderSnapshot(scene, options));
    options.view = wb::SnapshotOptions::View::kSide;
    options.height_px = 500;
    const std::string side = directory + "/wb_snapshot_side.png";
    wb::WritePng(side, wb::RenderSnapshot(scene, options));

    wb::ChartOptions chart_options;
    chart_options.title = "RMSE at the end of each loop, circle";
    const std::vector<wb::ChartSeries> series = {
        {"odometry", {150, 60, 170}, {0.313, 0.475, 0.631}},
        {"thesis", {120, 120, 120}, {0.21, 0.27, 0.30}},
        {"core", {0, 110, 220}, {0.08, 0.11, 0.12}},
    };
    const std::string chart = directory + "/wb_loop_error_chart.png";
    wb::WritePng(chart, wb::RenderLoopErrorChart(series, chart_options));

    wb::CurveChartOptions curve_options;
    const std::vector<wb::CurveSeries> curves = MakeCalibration(&curve_options);
    const std::string curve = directory + "/wb_curve_chart.png";
    wb::WritePng(curve, wb::RenderCurveChart(curves, curve_options));

    const wb::RendererInfo& info = wb::OffscreenRendererInfo();
    std::printf("renderer  %s\nversion   %s\nwrote     %s\n          %s\n          %s\n"
                "          %s\n",
                info.renderer.c_str(), info.version.c_str(), top.c_str(), side.c_str(),
                chart.c_str(), curve.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wb_snapshot_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
