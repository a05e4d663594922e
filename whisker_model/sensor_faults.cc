#include "whisker_model/sensor_faults.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "common/fields.h"
#include "common/option_rules.h"
#include "common/random.h"

namespace wb {

namespace {

// A magnet come loose against the sensor: ten times the field, clipped.
constexpr double kLooseMagnetGain = 10.0;

SensorFaultKind ParseKind(const std::string& name, const std::string& item) {
  for (SensorFaultKind k : {SensorFaultKind::kFrozen, SensorFaultKind::kZero, SensorFaultKind::kSaturated,
                            SensorFaultKind::kDrift, SensorFaultKind::kArrayLost, SensorFaultKind::kBrokenMast,
                            SensorFaultKind::kStuckMast}) {
    if (SensorFaultKindName(k) == name) return k;
  }
  throw std::invalid_argument("fault '" + item + "': unknown kind '" + name +
                              "'; expected frozen, zero, saturated, drift, array, broken, stuck or dropped");
}

double ParseNumber(const std::string& text, const std::string& item, const char* what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("fault '" + item + "': " + what + " '" + text + "' is not a number");
  }
  return value;
}

int16_t Clip(double value, int clip_lsb) {
  return static_cast<int16_t>(std::clamp(std::lround(value), -static_cast<long>(clip_lsb), static_cast<long>(clip_lsb)));
}

}  // namespace

std::string SensorFaultKindName(SensorFaultKind kind) {
  switch (kind) {
    case SensorFaultKind::kFrozen: return "frozen";
    case SensorFaultKind::kZero: return "zero";
    case SensorFaultKind::kSaturated: return "saturated";
    case SensorFaultKind::kDrift: return "drift";
    case SensorFaultKind::kArrayLost: return "array";
    case SensorFaultKind::kBrokenMast: return "broken";
    case SensorFaultKind::kStuckMast: return "stuck";
  }
  throw std::logic_error("unknown sensor fault kind");
}

bool IsMechanical(SensorFaultKind kind) {
  return kind == SensorFaultKind::kBrokenMast || kind == SensorFaultKind::kStuckMast;
}

std::string SensorFaultPlanSpec(const SensorFaultPlan& plan) {
  std::ostringstream spec;
  const char* separator = "";
  for (const SensorFault& f : plan.faults) {
    spec << separator << SensorFaultKindName(f.kind) << ':' << f.target << '@' << std::lround(f.start_s * 1000.0) / 1000.0;
    separator = ",";
  }
  if (plan.dropped_frame_fraction > 0.0) spec << separator << "dropped:" << plan.dropped_frame_fraction;
  return spec.str();
}

SensorFaultPlan ParseSensorFaultPlan(const std::string& spec, uint64_t seed) {
  SensorFaultPlan plan;
  plan.seed = seed;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw std::invalid_argument("fault '" + item + "': expected kind:target@start_s or dropped:fraction");
    }
    const std::string kind = item.substr(0, colon);
    const std::string rest = item.substr(colon + 1);
    if (kind == "dropped") {
      plan.dropped_frame_fraction = ParseNumber(rest, item, "fraction");
      if (plan.dropped_frame_fraction < 0.0 || plan.dropped_frame_fraction >= 1.0) {
        throw std::invalid_argument("fault '" + item + "': the dropped fraction must be in [0, 1)");
      }
      continue;
    }
    SensorFault fault;
    fault.kind = ParseKind(kind, item);
    const size_t at = rest.find('@');
    const double target = ParseNumber(rest.substr(0, at), item, "target");
    fault.start_s = at == std::string::npos ? 0.0 : ParseNumber(rest.substr(at + 1), item, "start");
    const int limit = fault.kind == SensorFaultKind::kArrayLost ? kNumArrays : kNumWhiskers;
    if (target != std::floor(target) || target < 0 || target >= limit) {
      throw std::invalid_argument("fault '" + item + "': target must be an integer in [0, " + std::to_string(limit) +
                                  ") (" + (limit == kNumArrays ? "array" : "whisker") + " index)");
    }
    if (fault.start_s < 0.0) throw std::invalid_argument("fault '" + item + "': start must not be negative");
    fault.target = static_cast<int>(target);
    plan.faults.push_back(fault);
  }
  return plan;
}

SensorFaultPlan MakeRandomSensorFaultPlan(uint64_t seed, int count, const std::vector<int>& candidates,
                                          double earliest_s, double latest_s,
                                          const std::vector<SensorFaultKind>& kinds) {
  if (kinds.empty()) throw std::invalid_argument("a random fault plan needs at least one fault kind");
  if (count < 0 || static_cast<size_t>(count) > candidates.size()) {
    throw std::invalid_argument("cannot make " + std::to_string(count) + " whisker faults among " +
                                std::to_string(candidates.size()) + " whiskers");
  }
  RandomStream random(seed, "sensor_faults");
  std::vector<int> pool = candidates;
  SensorFaultPlan plan;
  plan.seed = seed;
  for (int i = 0; i < count; ++i) {
    // Partial Fisher-Yates: distinct whiskers, independent of any std distribution.
    const size_t pick = i + static_cast<size_t>(random.NextU64() % (pool.size() - i));
    std::swap(pool[i], pool[pick]);
    SensorFault fault;
    fault.kind = kinds[static_cast<size_t>(i) % kinds.size()];
    fault.target = pool[i];
    fault.start_s = random.Uniform(earliest_s, latest_s);
    plan.faults.push_back(fault);
  }
  return plan;
}

SensorFaultInjector::SensorFaultInjector(SensorFaultPlan plan, int clip_lsb)
    : plan_(std::move(plan)),
      clip_lsb_(clip_lsb),
      started_(plan_.faults.size(), false),
      frozen_lsb_(plan_.faults.size()) {
  for (const SensorFault& f : plan_.faults) {
    if (IsMechanical(f.kind)) {
      throw std::invalid_argument("fault '" + SensorFaultKindName(f.kind) + ":" + std::to_string(f.target) +
                                  "' is a mechanical mast fault: record it with `whiskerbench simulate --mast-faults`, "
                                  "it cannot be injected into readings");
    }
  }
}

bool SensorFaultInjector::Apply(int64_t stamp_ns, std::array<std::array<int16_t, 3>, kNumWhiskers>* readings_lsb) {
  const double t_s = static_cast<double>(stamp_ns) * 1e-9;
  for (size_t i = 0; i < plan_.faults.size(); ++i) {
    const SensorFault& f = plan_.faults[i];
    if (t_s < f.start_s) continue;
    if (f.kind == SensorFaultKind::kArrayLost) {
      for (int w = f.target * 8; w < f.target * 8 + 8; ++w) (*readings_lsb)[static_cast<size_t>(w)] = {0, 0, 0};
      continue;
    }
    std::array<int16_t, 3>& r = (*readings_lsb)[static_cast<size_t>(f.target)];
    if (!started_[i]) {
      started_[i] = true;
      frozen_lsb_[i] = r;
    }
    switch (f.kind) {
      case SensorFaultKind::kFrozen: r = frozen_lsb_[i]; break;
      case SensorFaultKind::kZero: r = {0, 0, 0}; break;
      case SensorFaultKind::kSaturated:
        for (int16_t& axis : r) axis = Clip(kLooseMagnetGain * axis, clip_lsb_);
        break;
      case SensorFaultKind::kDrift: {
        const double gain = std::max(0.0, 1.0 - f.drift_per_s * (t_s - f.start_s));
        for (int16_t& axis : r) axis = Clip(gain * axis, clip_lsb_);
        break;
      }
      case SensorFaultKind::kArrayLost:
      case SensorFaultKind::kBrokenMast:
      case SensorFaultKind::kStuckMast: break;
    }
  }
  if (plan_.dropped_frame_fraction <= 0.0) return true;
  // One draw per frame from a stream keyed by the stamp: the same frames drop
  // whichever frames were read before.
  RandomStream drop(plan_.seed, "sensor_faults/dropped", static_cast<uint64_t>(stamp_ns));
  return drop.Uniform01() >= plan_.dropped_frame_fraction;
}

bool SensorHealthOptions::IsValid(std::string* why) const {
  return RequireAtLeast(zero_reads_to_fault, 1, "zero_reads_to_fault", why) &&
         // One frame cannot repeat: with 1 every reading would be frozen.
         RequireAtLeast(frozen_frames_to_fault, 2, "frozen_frames_to_fault", why) &&
         RequirePositive(implausible_residual_mT, "implausible_residual_mT", why) &&
         RequireAtLeast(implausible_frames_to_fault, 1, "implausible_frames_to_fault", why) &&
         RequireAtLeast(healthy_frames_to_recover, 1, "healthy_frames_to_recover", why) &&
         RequireAtLeast(clip_lsb, 1, "clip_lsb", why);
}

SensorHealthMonitor::SensorHealthMonitor(const SensorHealthOptions& options) : options_(options) {
  ThrowUnlessValid(__func__, options_);
}

SensorHealthMonitor::Verdict SensorHealthMonitor::Observe(int64_t stamp_ns, const std::array<int16_t, 3>& reading) {
  const bool zero = reading[0] == 0 && reading[1] == 0 && reading[2] == 0;
  const bool saturated = std::any_of(reading.begin(), reading.end(),
                                     [&](int16_t axis) { return std::abs(axis) >= options_.clip_lsb; });
  const bool repeated = has_previous_ && reading == previous_;
  previous_ = reading;
  has_previous_ = true;
  zero_run_ = zero ? zero_run_ + 1 : 0;
  frozen_run_ = repeated ? frozen_run_ + 1 : 0;
  if (zero) {
    if (zero_run_ == options_.zero_reads_to_fault) Declare(stamp_ns, "zero");
    return Judge(Verdict::kZero);
  }
  if (saturated) {
    if (!faulty_) Declare(stamp_ns, "saturated");
    return Judge(Verdict::kSaturated);
  }
  if (options_.detect_frozen && frozen_run_ + 1 >= options_.frozen_frames_to_fault) {
    if (frozen_run_ + 1 == options_.frozen_frames_to_fault) Declare(stamp_ns, "frozen");
    return Judge(Verdict::kFrozen);
  }
  return Verdict::kPlausible;  // ObserveResidual gives the verdict on a plausible raw reading
}

SensorHealthMonitor::Verdict SensorHealthMonitor::ObserveResidual(int64_t stamp_ns, double residual_norm_mT) {
  const bool implausible = !(residual_norm_mT <= options_.implausible_residual_mT);
  implausible_run_ = implausible ? implausible_run_ + 1 : 0;
  if (implausible_run_ == options_.implausible_frames_to_fault) Declare(stamp_ns, "implausible");
  return Judge(implausible ? Verdict::kImplausible : Verdict::kPlausible);
}

// A bad reading is excluded; so is every reading while the unit is declared
// faulty, until enough plausible ones in a row clear it.
SensorHealthMonitor::Verdict SensorHealthMonitor::Judge(Verdict verdict) {
  if (verdict != Verdict::kPlausible) {
    healthy_run_ = 0;
    ++excluded_;
    return verdict;
  }
  if (!faulty_) return verdict;
  if (++healthy_run_ >= options_.healthy_frames_to_recover) {
    faulty_ = false;
    return verdict;
  }
  ++excluded_;
  return Verdict::kFaulty;
}

void SensorHealthMonitor::Declare(int64_t stamp_ns, const std::string& kind) {
  faulty_ = true;
  healthy_run_ = 0;
  if (declarations_.empty() || declarations_.back().kind != kind) declarations_.push_back({kind, stamp_ns});
}

}  // namespace wb
