#pragma once

// Strip chart of repeated trials in groups, e.g. each estimator's difference to
// odometry per seed: one dot per value, side by side in the order given (spread
// evenly, not jittered at random, so the same inputs give the same pixels), the
// group's mean as a bar across its dots and its 95 % interval as a whisker
// right of them, and a line at 0 (odometry). Values may be negative. Shapes
// are triangles (renderer.h), as in chart.h.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "golden/image.h"

namespace wb {

struct StripGroup {
  std::string label;  // under the group on the x axis
  Rgb8 rgb{0, 0, 0};  // of its dots
  std::vector<double> values;  // one dot each, finite
  // The bar, and the whisker from interval_low to interval_high; the caller's
  // statistics, so the chart shows the numbers its report prints. An interval
  // of NaN draws no whisker (fewer than two values).
  double mean = 0.0;
  double interval_low = std::numeric_limits<double>::quiet_NaN();
  double interval_high = std::numeric_limits<double>::quiet_NaN();
};

struct StripChartOptions {
  int width_px = 900;
  int height_px = 520;
  int margin_px = 24;
  std::string title;
  std::string x_label = "estimator";
  std::string y_label = "difference to odometry [%]";
  // The line at 0 and its legend row: what the values are measured against.
  std::string zero_label = "odometry";
  Rgb8 zero_rgb{90, 90, 90};
  int zero_line_width_px = 2;  // whole pixels, so it covers whole rows
  // Legend rows of a dot and of the bar with its whisker.
  std::string dot_label = "one seed";
  std::string summary_label = "mean, 95 % interval";
  // Large enough to see a single seed; the legend's dot is as large.
  double dot_diameter_px = 10.0;
  // Centre to centre of neighbouring dots, less where a group's dots would take
  // more than half its column.
  double dot_spacing_px = 16.0;
  // Bar and whisker, whole pixels; dark, so they stand out from the dots.
  int summary_line_width_px = 3;
  Rgb8 summary_rgb{40, 40, 40};
  Rgb8 background_rgb{255, 255, 255};
  // Font pixels per screen pixel for labels (the title uses one more).
  int text_scale = 2;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Where the chart puts data: group k (from 0) is centred at column
// origin_px.x + px_per_group * k, value v at row origin_px.y - px_per_value * v;
// pixel (c, r) covers [c, c+1) x [r, r+1).
struct StripChartView {
  double px_per_group = 1.0;
  double px_per_value = 1.0;
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();
  // Every group's dots: centre to centre, and their middle left of the group's
  // centre by dot_shift_px; the whisker right of it by whisker_shift_px.
  double dot_spacing_px = 0.0;
  double dot_shift_px = 0.0;
  double whisker_shift_px = 0.0;

  Eigen::Vector2d ToPixel(double group, double value) const;
  // Centre of dot 'index' of a group's 'count' (>= 1) dots.
  Eigen::Vector2d DotPixel(int group, size_t index, size_t count, double value) const;
  // Middle column of the group's whisker.
  double WhiskerX(int group) const;
};

// The view RenderStripChart uses: groups -0.5..N-0.5 across the plot, values
// over a rounded range that holds 0, every value and interval. Throws
// std::invalid_argument for invalid options, no groups, a group without values,
// a value or mean that is not finite, or an interval that is neither NaN nor
// finite with low <= high.
StripChartView ComputeStripChartView(const std::vector<StripGroup>& groups, const StripChartOptions& options);

// Renders the chart (top row first); same inputs, same pixels. Throws like
// ComputeStripChartView, std::runtime_error if the renderer fails.
Image RenderStripChart(const std::vector<StripGroup>& groups, const StripChartOptions& options = {});

}  // namespace wb
