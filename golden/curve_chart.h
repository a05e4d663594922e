#pragma once

// Curve chart of sampled values over x (time, frame), e.g. the difference score of
// the place-recognition calibration over the frames of two turns on the spot
// (Fig. 4 and 12 of the calibration paper): one polyline per series, horizontal
// lines (the threshold), vertical lines (the detected turn ends) and shaded x
// ranges (the novel and the familiar turn), with axes, ticks, legend and title.
// Lines are triangles (renderer.h), as in chart.h.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "golden/image.h"

namespace wb {

struct CurveSeries {
  std::string label;  // legend text; an empty label is left out of the legend
  Rgb8 rgb{0, 0, 0};
  // y[i] is the value at x = x_start + i * x_step (CurveChartOptions); NaN leaves a
  // gap. Values are >= 0: the y axis starts at 0.
  std::vector<double> y;
};

struct CurveChartOptions {
  int width_px = 900;
  int height_px = 520;
  int margin_px = 24;
  std::string title;
  std::string x_label = "time [s]";
  std::string y_label = "difference score";
  // Sample i of every series sits at x = x_start + i * x_step; x_step > 0.
  double x_start = 0.0;
  double x_step = 1.0;

  // A line across the plot at y = value (horizontal_lines, value >= 0, e.g. the
  // threshold) or x = value (vertical_lines, e.g. where a turn ends; outside the
  // samples' x range it is not drawn). An empty label is left out of the legend.
  struct Line {
    std::string label;
    double value = 0.0;
    Rgb8 rgb{0, 0, 0};
  };
  std::vector<Line> horizontal_lines;
  std::vector<Line> vertical_lines;
  // The x range [x0, x1) (x0 < x1) shaded over the plot's full height, behind
  // everything else, clipped to the samples' x range: whole pixel columns from
  // round(px(x0)) to round(px(x1)) exclusive, px as in CurveChartView. Drawn opaque
  // (the renderer does not blend), so pick a light colour; a later band covers an
  // earlier one.
  struct Band {
    std::string label;
    double x0 = 0.0;
    double x1 = 0.0;
    Rgb8 rgb{230, 238, 250};
  };
  std::vector<Band> bands;

  // Series lines; thinner than the loop chart's, since a series may have
  // thousands of samples.
  double line_width_px = 1.5;
  // Horizontal and vertical lines, in whole pixels so each covers whole rows or
  // columns, among them the one that holds its value.
  int reference_line_width_px = 2;
  Rgb8 background_rgb{255, 255, 255};
  // Font pixels per screen pixel for labels (the title uses one more).
  int text_scale = 2;

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// Where the chart puts data: pixel = (origin_px.x + px_per_x * x,
// origin_px.y - px_per_y * y); pixel (c, r) covers [c, c+1) x [r, r+1).
struct CurveChartView {
  double px_per_x = 1.0;
  double px_per_y = 1.0;
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d ToPixel(double x, double y) const;
};

// The view RenderCurveChart uses: x from x_start (left edge of the plot) to the
// last sample of the longest series (right edge; one x_step for a single sample),
// y from 0 (bottom row) to a rounded-up maximum over the series and the horizontal
// lines (top row). Throws std::invalid_argument for invalid options, no series, a
// series without samples, or a negative or infinite value.
CurveChartView ComputeCurveChartView(const std::vector<CurveSeries>& series,
                                     const CurveChartOptions& options);

// Renders the chart (top row first); same inputs, same pixels. Throws like
// ComputeCurveChartView, std::runtime_error if the renderer fails.
Image RenderCurveChart(const std::vector<CurveSeries>& series,
                       const CurveChartOptions& options = {});

}  // namespace wb
