#include "study/place_calibration_outputs.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include "golden/curve_chart.h"

namespace wb {

std::string ScoresCsv(const PlaceCalibrationResult& r) {
  const SpinCalibration& c = r.calibration;
  std::ostringstream csv;
  csv << std::setprecision(17);
  csv << "template,time_s,true_turn_deg,min_score,detection_score,filtered_score,region\n";
  for (size_t j = 0; j < c.min_score.size(); ++j) {
    csv << j << ',' << r.template_time_s[j] << ',' << r.true_turn_deg[j] << ',' << c.min_score[j] << ','
        << c.detection_score[j] << ',' << c.filtered_score[j] << ',' << SpinRegionName(c.region[j]) << '\n';
  }
  return csv.str();
}

Image ScoresChart(const PlaceCalibrationResult& r, const std::string& title) {
  const SpinCalibration& c = r.calibration;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto finite_or_gap = [&](const std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (size_t j = 0; j < v.size(); ++j) out[j] = std::isfinite(v[j]) ? v[j] : nan;
    return out;
  };
  std::vector<CurveSeries> series = {{"minimum difference score D", {150, 150, 150}, finite_or_gap(c.min_score)},
                                     {"filtered detection score r (eq. 9)", {0, 114, 189}, finite_or_gap(c.filtered_score)}};
  CurveChartOptions options;
  options.title = title;
  options.x_label = "time since the turning began [s]";
  options.x_start = 0.0;
  options.x_step = r.template_time_s.size() > 1 ? r.template_time_s[1] - r.template_time_s[0] : 1.0;
  auto time_of = [&](int index) { return r.template_time_s[static_cast<size_t>(index)] - r.turn_start_s; };
  if (c.novel_begin >= 0 && c.novel_end > c.novel_begin) {
    options.bands.push_back({"novel turn", time_of(c.novel_begin), time_of(c.novel_end - 1), {255, 236, 200}});
  }
  if (c.first_turn_end >= 0 && c.second_turn_end > c.first_turn_end) {
    options.bands.push_back({"familiar turn", time_of(c.first_turn_end), time_of(c.second_turn_end - 1), {210, 235, 210}});
  }
  if (c.first_turn_end >= 0) options.vertical_lines.push_back({"turn ends found", time_of(c.first_turn_end), {217, 83, 25}});
  if (c.second_turn_end >= 0) options.vertical_lines.push_back({"", time_of(c.second_turn_end), {217, 83, 25}});
  if (std::isfinite(c.threshold.s_thresh)) {
    options.horizontal_lines.push_back({"threshold (eq. 4)", c.threshold.s_thresh, {126, 47, 142}});
  }
  return RenderCurveChart(series, options);
}

}  // namespace wb
