#include "slam/internal/odometry_scale.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_rules.h"

namespace wb {
namespace internal {

namespace {
constexpr int kWhiskersPerArray = 8;  // index = array * 8 + column (whisker_layout.h)
constexpr double kGroupMaxTravel_m = 0.7;  // events of one edge lie within the whisker field's length (0.525 m)
constexpr double kGroupMaxTurn_rad = 0.05;  // the robot drives straight while one edge passes
constexpr double kGroupMinSpread_m = 0.2;  // of the tips' forward coordinates
constexpr double kMinScale = 0.8;  // plausible true/odometry distance ratios
constexpr double kMaxScale = 1.25;
}  // namespace

bool OdometryScaleOptions::IsValid(std::string* why) const {
  return RequireAtLeast(min_groups, 1, "min_groups", why) &&
         RequireAtLeast(group_min_whiskers, 2, "group_min_whiskers", why) &&
         RequireNotNegative(group_max_rms_m, "group_max_rms_m", why) &&
         RequireAtLeast(min_free_frames, 0, "min_free_frames", why);
}

OdometryScaleEstimator::OdometryScaleEstimator(const OdometryScaleOptions& options) : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("odometry scale: " + why);
}

void OdometryScaleEstimator::AddFrame(double forward_step_m, double yaw_rad, const std::vector<int>& touching_whiskers,
                                      const std::vector<double>& tip_forward_m) {
  s_m_ += forward_step_m;
  std::vector<char> touching(whiskers_.size(), 0);
  for (size_t i = 0; i < touching_whiskers.size(); ++i) {
    const int w = touching_whiskers[i];
    if (w < 0) continue;
    if (static_cast<size_t>(w) >= whiskers_.size()) {
      whiskers_.resize(static_cast<size_t>(w) + 1);
      touching.resize(whiskers_.size(), 0);
    }
    touching[static_cast<size_t>(w)] = 1;
    whiskers_[static_cast<size_t>(w)].last_tip_forward_m = tip_forward_m[i];
  }
  for (size_t w = 0; w < whiskers_.size(); ++w) {
    WhiskerState& state = whiskers_[w];
    const bool now = touching[w] != 0;
    if (now == state.touching) {
      ++state.frames_in_state;
      continue;
    }
    // An onset after a free stretch, or a release after a touching stretch:
    // both mark an edge passing this whisker's tip.
    if (state.frames_in_state >= options_.min_free_frames) {
      const int key = 2 * (static_cast<int>(w) / kWhiskersPerArray) + (now ? 0 : 1);
      AddEvent(key, {static_cast<int>(w), state.last_tip_forward_m, s_m_}, yaw_rad);
    }
    state.touching = now;
    state.frames_in_state = 1;
  }
}

void OdometryScaleEstimator::AddEvent(int group_key, const Event& event, double yaw_rad) {
  if (static_cast<size_t>(group_key) >= open_groups_.size()) open_groups_.resize(static_cast<size_t>(group_key) + 1);
  Group& group = open_groups_[static_cast<size_t>(group_key)];
  const double turn_rad = std::abs(std::remainder(yaw_rad - group.yaw_rad, 2.0 * M_PI));
  if (!group.events.empty() &&
      (std::abs(event.s_m - group.first_s_m) > kGroupMaxTravel_m || turn_rad > kGroupMaxTurn_rad)) {
    Evaluate(group);
    group.events.clear();
  }
  if (group.events.empty()) {
    group.first_s_m = event.s_m;
    group.yaw_rad = yaw_rad;
  }
  for (const Event& e : group.events) {
    if (e.whisker == event.whisker) return;  // first event per whisker and edge
  }
  group.events.push_back(event);
}

// Least squares s = a - x / scale over the group's events (x the tip's forward coordinate).
void OdometryScaleEstimator::Evaluate(const Group& group) {
  const int n = static_cast<int>(group.events.size());
  if (n < options_.group_min_whiskers) return;
  double mean_x = 0.0, mean_s = 0.0, min_x = 1e9, max_x = -1e9;
  for (const Event& e : group.events) {
    mean_x += e.tip_forward_m / n;
    mean_s += e.s_m / n;
    min_x = std::min(min_x, e.tip_forward_m);
    max_x = std::max(max_x, e.tip_forward_m);
  }
  if (max_x - min_x < kGroupMinSpread_m) return;
  double sxx = 0.0, sxs = 0.0;
  for (const Event& e : group.events) {
    sxx += (e.tip_forward_m - mean_x) * (e.tip_forward_m - mean_x);
    sxs += (e.tip_forward_m - mean_x) * (e.s_m - mean_s);
  }
  const double slope = sxs / sxx;  // = -1 / scale
  if (!(slope < 0.0)) return;
  const double scale = -1.0 / slope;
  if (scale < kMinScale || scale > kMaxScale) return;
  double sum_r2 = 0.0;
  for (const Event& e : group.events) {
    const double r = e.s_m - (mean_s + slope * (e.tip_forward_m - mean_x));
    sum_r2 += r * r;
  }
  if (std::sqrt(sum_r2 / n) > options_.group_max_rms_m) return;
  estimates_.emplace_back(scale, sxx);
  if (groups() < options_.min_groups) return;
  std::vector<std::pair<double, double>> sorted = estimates_;
  std::sort(sorted.begin(), sorted.end());
  double total = 0.0;
  for (const auto& [s, w] : sorted) total += w;
  double cumulative = 0.0;
  for (const auto& [s, w] : sorted) {
    cumulative += w;
    if (cumulative >= 0.5 * total) {
      scale_ = s;
      break;
    }
  }
}

}  // namespace internal
}  // namespace wb
