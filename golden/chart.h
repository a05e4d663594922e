#pragma once

// Line chart of the error per loop (x = loop 1..N, y = RMSE in metres) for several
// labelled series, e.g. odometry, thesis and core, as in a study report. Lines and
// markers are triangles (renderer.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "golden/image.h"

namespace wb {

struct ChartSeries {
  std::string label;
  Rgb8 rgb{0, 0, 0};
  // rmse_m[i] is the RMSE at the end of loop i + 1; NaN leaves a gap.
  std::vector<double> rmse_m;
};

struct ChartOptions {
  int width_px = 900;
  int height_px = 520;
  int margin_px = 24;
  std::string title;
  std::string x_label = "loop";
  std::string y_label = "RMSE [m]";
  double line_width_px = 2.5;
  // Side of the markers; series k uses shape k mod 3 (square, diamond, triangle).
  double marker_size_px = 10.0;
  Rgb8 background_rgb{255, 255, 255};
  // Font pixels per screen pixel for labels (the title uses one more).
  int text_scale = 2;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Where the chart puts data: pixel = (origin_px.x + px_per_loop * loop,
// origin_px.y - px_per_metre * rmse_m).
struct ChartView {
  double px_per_loop = 1.0;
  double px_per_metre = 1.0;
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d ToPixel(double loop, double rmse_m) const;
};

// The view RenderLoopErrorChart uses: loops 0.5..N+0.5, RMSE 0..a rounded-up
// maximum. Throws std::invalid_argument for invalid options, no series, a series
// without values, or a negative or infinite value.
ChartView ComputeLoopErrorChartView(const std::vector<ChartSeries>& series,
                                    const ChartOptions& options);

// Renders the chart (top row first); same inputs, same pixels. Throws like
// ComputeLoopErrorChartView, std::runtime_error if the renderer fails.
Image RenderLoopErrorChart(const std::vector<ChartSeries>& series,
                           const ChartOptions& options = {});

}  // namespace wb
