#include "slam/place_recognition/place_recognition.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/option_rules.h"

namespace wb {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SuperTemplate EmptyTemplate(int window_frames) {
  SuperTemplate t;
  t.window_frames = window_frames;
  const size_t slots = static_cast<size_t>(window_frames) * kTemplateSlotsPerFrame;
  t.value_01.assign(slots, 0.0f);
  t.valid.assign(slots, 0.0f);
  return t;
}

// Eq. 1 as DifferenceScore, but given up, returning a value >= bound, once the
// slots summed so far alone put the score at bound or above (with at most
// max_common slots in common): a best match needs only the exact score of
// the templates that could beat it. Partial sums in 16 lanes in a fixed
// order (vectorised, the same result on every run and whatever the bound).
double BoundedScore(const SuperTemplate& a, const SuperTemplate& b, int max_common, double bound) {
  const size_t n = a.value_01.size();
  const auto well_formed = [](const SuperTemplate& t) {
    return t.window_frames >= 0 && t.value_01.size() == static_cast<size_t>(t.window_frames) * kTemplateSlotsPerFrame &&
           t.valid.size() == t.value_01.size();
  };
  if (!well_formed(a) || !well_formed(b)) {
    throw std::invalid_argument("difference score: a template without window_frames * " +
                                std::to_string(kTemplateSlotsPerFrame) + " slots");
  }
  if (a.window_frames != b.window_frames) {
    throw std::invalid_argument("difference score: templates of different window lengths");
  }
  constexpr size_t kLanes = 16;
  constexpr size_t kChunk = kTemplateSlotsPerFrame / 2;  // slots between two looks at the bound
  static_assert(kChunk % kLanes == 0, "a chunk is whole lanes");
  std::array<float, kLanes> sum{};
  std::array<float, kLanes> common{};  // whole numbers up to 2^24: exact in float
  const auto total = [&sum] {
    double t = 0.0;
    for (const float lane : sum) t += lane;
    return t;
  };
  for (size_t chunk = 0; chunk < n; chunk += kChunk) {
    for (size_t x = chunk; x < chunk + kChunk; x += kLanes) {
      for (size_t l = 0; l < kLanes; ++l) {
        const float both = a.valid[x + l] * b.valid[x + l];
        sum[l] += both * std::abs(a.value_01[x + l] - b.value_01[x + l]);
        common[l] += both;
      }
    }
    // The lanes only grow and s <= max_common, so the final score is at least this.
    if (bound < kInfinity && max_common > 0) {
      const double at_least = total() / max_common;
      if (at_least >= bound) return at_least;
    }
  }
  double s = 0.0;
  for (const float lane : common) s += lane;
  return s == 0.0 ? kInfinity : total() / s;
}

// The median of the values (a copy: nth_element reorders); the upper one of an even count.
double Median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// One turn's end in score[begin, end): the detection and the placement
// documented at CalibrateFromSpins. Writes r (eq. 9) into filtered[begin, end).
struct TurnEnd {
  int detected = -1;  // first j with r(j) <= (1 - descent_fraction) * novel level
  double novel_level = 0.0;
};

TurnEnd DetectTurnEnd(const std::vector<double>& score, int begin, int end, const SpinCalibrationOptions& options,
                      std::vector<double>* filtered) {
  TurnEnd turn;
  const int gap = options.min_gap + 1;
  std::vector<int> scored_count(static_cast<size_t>(std::max(end - begin, 0)));
  std::vector<double> scored;  // the finite scores of the turn so far
  double r = kNaN;
  for (int j = begin; j < end; ++j) {
    const double d = score[static_cast<size_t>(j)];
    // An infinite score (no slot in common with any template old enough) says
    // nothing about familiarity: r holds its value.
    if (std::isfinite(d)) {
      r = std::isnan(r) ? d : options.k1 * r + (1.0 - options.k1) * d;
      scored.push_back(d);
    }
    (*filtered)[static_cast<size_t>(j)] = r;
    scored_count[static_cast<size_t>(j - begin)] = static_cast<int>(scored.size());
  }
  for (int j = begin; j < end; ++j) {
    // A turn is longer than its descent (gap templates): before that many
    // scores the median is not yet the novel level.
    const int count = scored_count[static_cast<size_t>(j - begin)];
    if (count < gap) continue;
    const double novel_level =
        Median(std::vector<double>(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(count)));
    const double level = (1.0 - options.descent_fraction) * novel_level;
    // And r stays down for gap templates (or to the end of the turns): a
    // familiar heading, not a passing resemblance within the novel turn.
    bool stays = true;
    for (int k = j; stays && k < std::min(j + gap, end); ++k) stays = (*filtered)[static_cast<size_t>(k)] <= level;
    if (stays) {
      turn.detected = j;
      turn.novel_level = novel_level;
      break;
    }
  }
  return turn;
}

// The full turn from the descent around a detection (documented at
// CalibrateFromSpins): where the line fitted to the scores in the band, the
// noise floor taken out, reaches 0. -1 with fewer than three scores in the
// band, no fall, or the full turn outside [begin, end).
int PlaceTurnEnd(const std::vector<double>& score, const std::vector<double>& filtered, int begin, int end,
                 int detected, int gap, double familiar_level, double novel_level,
                 const SpinCalibrationOptions& options) {
  const double low = familiar_level + options.descent_fit_low * (novel_level - familiar_level);
  const double high = familiar_level + options.descent_fit_high * (novel_level - familiar_level);
  // The descent begins where r last rose: scores before it belong to the
  // novel turn, whose own rises through the band would tilt the line.
  int descent_begin = detected;
  while (descent_begin > std::max(begin, detected - gap) &&
         !(filtered[static_cast<size_t>(descent_begin - 1)] < filtered[static_cast<size_t>(descent_begin)])) {
    --descent_begin;
  }
  std::vector<double> js, ds;
  for (int j = descent_begin; j < std::min(end, detected + gap); ++j) {
    const double d = score[static_cast<size_t>(j)];
    if (d >= low && d <= high) {
      js.push_back(j);
      ds.push_back(std::sqrt(d * d - familiar_level * familiar_level));  // d >= low >= familiar_level
    }
  }
  if (js.size() < 3) return -1;
  double j_mean = 0.0, d_mean = 0.0;
  for (size_t k = 0; k < js.size(); ++k) {
    j_mean += js[k] / static_cast<double>(js.size());
    d_mean += ds[k] / static_cast<double>(js.size());
  }
  double sjd = 0.0, sjj = 0.0;
  for (size_t k = 0; k < js.size(); ++k) {
    sjd += (js[k] - j_mean) * (ds[k] - d_mean);
    sjj += (js[k] - j_mean) * (js[k] - j_mean);
  }
  if (!(sjj > 0.0) || !(sjd < 0.0)) return -1;
  const double full_turn = j_mean - d_mean * sjj / sjd;  // the fitted line's zero
  if (!(full_turn >= begin && full_turn < end)) return -1;
  return static_cast<int>(std::lround(full_turn));
}

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0.0 ? "inf" : "-inf";
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

}  // namespace

bool SuperTemplateOptions::IsValid(std::string* why) const {
  return RequireAtLeast(window_frames, 1, "window_frames", why);
}

bool TemplateMemoryOptions::IsValid(std::string* why) const {
  return RequireAtLeast(min_gap, 0, "min_gap", why) &&
         (std::isfinite(s_thresh) || Require(false, "s_thresh must be a finite number", why));
}

bool SpinCalibrationOptions::IsValid(std::string* why) const {
  return RequireAtLeast(min_gap, 0, "min_gap", why) &&
         Require(k1 >= 0.0 && k1 < 1.0, "k1 must be at least 0 and below 1, got " + NumberText(k1), why) &&
         Require(descent_fraction > 0.0 && descent_fraction < 1.0,
                 "descent_fraction must be above 0 and below 1, got " + NumberText(descent_fraction), why) &&
         RequireNotNegative(descent_fit_low, "descent_fit_low", why) &&
         Require(descent_fit_high > descent_fit_low && descent_fit_high <= 1.0,
                 "descent_fit_high must be above descent_fit_low (" + NumberText(descent_fit_low) + ") and at most 1, got " +
                     NumberText(descent_fit_high),
                 why);
}

int SuperTemplate::ValidSlots() const {
  int n = 0;
  for (const float v : valid) n += v > 0.0f;
  return n;
}

SuperTemplateBuilder::SuperTemplateBuilder(const SuperTemplateOptions& options)
    : options_(options), window_(static_cast<size_t>(std::max(options.window_frames, 0))) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("super template: " + why);
}

void SuperTemplateBuilder::AddFrame(const std::vector<NormalisedReading>& readings) {
  for (const NormalisedReading& reading : readings) {
    if (reading.whisker < 0 || reading.whisker >= kTemplateWhiskers) {
      throw std::invalid_argument("super template: whisker index " + std::to_string(reading.whisker) +
                                  " outside 0.." + std::to_string(kTemplateWhiskers - 1));
    }
  }
  window_[static_cast<size_t>(frames_fed_ % options_.window_frames)] = readings;
  ++frames_fed_;
}

SuperTemplate SuperTemplateBuilder::Current() const {
  SuperTemplate t = EmptyTemplate(options_.window_frames);
  for (int k = 0; k < options_.window_frames; ++k) {
    // Frame k of the window (oldest first) was fed as frame number `fed`.
    const int64_t fed = frames_fed_ - options_.window_frames + k;
    if (fed < 0) continue;
    for (const NormalisedReading& reading : window_[static_cast<size_t>(fed % options_.window_frames)]) {
      for (int a = 0; a < kTemplateAxes; ++a) {
        const size_t slot = static_cast<size_t>((k * kTemplateWhiskers + reading.whisker) * kTemplateAxes + a);
        t.value_01[slot] = reading.field_01[static_cast<size_t>(a)];
        t.valid[slot] = 1.0f;
      }
    }
  }
  return t;
}

double DifferenceScore(const SuperTemplate& a, const SuperTemplate& b) {
  return BoundedScore(a, b, kTemplateSlotsPerFrame * a.window_frames, kInfinity);
}

TemplateMemory::TemplateMemory(const TemplateMemoryOptions& options) : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("template memory: " + why);
}

TemplateMatch TemplateMemory::Match(const SuperTemplate& query) const {
  TemplateMatch best;
  best.score = kInfinity;
  const int comparable = size() - options_.min_gap;
  const int query_slots = query.ValidSlots();
  for (int i = 0; i < comparable; ++i) {
    const double d = BoundedScore(query, templates_[static_cast<size_t>(i)],
                                  std::min(query_slots, valid_slots_[static_cast<size_t>(i)]), best.score);
    if (d < best.score) {
      best.score = d;
      best.index = i;
    }
  }
  best.familiar = best.score <= options_.s_thresh;
  return best;
}

int TemplateMemory::Add(SuperTemplate t) {
  valid_slots_.push_back(t.ValidSlots());
  templates_.push_back(std::move(t));
  return size() - 1;
}

const char* SpinRegionName(SpinRegion region) {
  switch (region) {
    case SpinRegion::kUnscored: return "unscored";
    case SpinRegion::kNovel: return "novel";
    case SpinRegion::kApproach: return "approach";
    case SpinRegion::kFamiliar: return "familiar";
    case SpinRegion::kAfter: return "after";
    case SpinRegion::kUndetermined: return "undetermined";
  }
  return "?";
}

SpinThreshold ThresholdFromScores(const std::vector<double>& min_score, int novel_begin, int novel_end,
                                  int familiar_begin, int familiar_end) {
  const int n = static_cast<int>(min_score.size());
  if (novel_begin < 0 || novel_end > n || familiar_begin < 0 || familiar_end > n) {
    throw std::invalid_argument("spin threshold: region bounds outside the scores");
  }
  double min_novel = kInfinity, max_familiar = -kInfinity, min_familiar = kInfinity;
  for (int j = novel_begin; j < novel_end; ++j) {
    const double d = min_score[static_cast<size_t>(j)];
    if (std::isfinite(d)) min_novel = std::min(min_novel, d);
  }
  for (int j = familiar_begin; j < familiar_end; ++j) {
    const double d = min_score[static_cast<size_t>(j)];
    if (!std::isfinite(d)) continue;
    max_familiar = std::max(max_familiar, d);
    min_familiar = std::min(min_familiar, d);
  }
  SpinThreshold t;
  if (!std::isfinite(min_novel) || !std::isfinite(max_familiar)) {
    t.s_thresh = t.max_familiar = t.min_familiar = t.min_novel = t.confidence = kNaN;
    return t;
  }
  t.min_novel = min_novel;
  t.max_familiar = max_familiar;
  t.min_familiar = min_familiar;
  t.s_thresh = max_familiar;
  const double spread = max_familiar - min_familiar;
  if (spread > 0.0) {
    t.confidence = (min_novel - max_familiar) / spread;
  } else {
    t.confidence = min_novel > max_familiar ? kInfinity : 0.0;
  }
  t.failed = !(t.confidence >= 1.0);
  return t;
}

namespace {

// d(b) of template j against the memory from template `first` on (eq. 2
// with the gap), the nearest first: it is usually the best, and bounds the rest early.
class GappedMemory {
 public:
  GappedMemory(const std::vector<SuperTemplate>& templates, int gap) : templates_(templates), gap_(gap) {
    for (const SuperTemplate& t : templates) valid_slots_.push_back(t.ValidSlots());
  }

  double MinScore(int j, int first) const {
    double best = kInfinity;
    const SuperTemplate& query = templates_[static_cast<size_t>(j)];
    for (int i = j - gap_; i >= first; --i) {
      const int max_common = std::min(valid_slots_[static_cast<size_t>(j)], valid_slots_[static_cast<size_t>(i)]);
      best = std::min(best, BoundedScore(query, templates_[static_cast<size_t>(i)], max_common, best));
    }
    return best;
  }

 private:
  const std::vector<SuperTemplate>& templates_;
  int gap_;
  std::vector<int> valid_slots_;
};

// Nothing scored, nothing found: every score infinite, r and the threshold NaN.
SpinCalibration Unscored(int n) {
  SpinCalibration c;
  c.min_score.assign(static_cast<size_t>(n), kInfinity);
  c.detection_score.assign(static_cast<size_t>(n), kInfinity);
  c.filtered_score.assign(static_cast<size_t>(n), kNaN);
  c.region.assign(static_cast<size_t>(n), SpinRegion::kUndetermined);
  c.threshold.s_thresh = c.threshold.max_familiar = c.threshold.min_familiar = c.threshold.min_novel = kNaN;
  c.threshold.confidence = kNaN;
  return c;
}

// Marks the calibration failed for this reason; false, to return with.
bool Fail(const std::string& why, SpinCalibration* c) {
  c->failed = true;
  c->reason = why;
  return false;
}

// D, over the whole memory; the first scored template begins the novel region (N1).
bool ScoreAll(const GappedMemory& memory, SpinCalibration* c) {
  const int n = static_cast<int>(c->min_score.size());
  for (int j = 0; j < n; ++j) {
    const double best = memory.MinScore(j, 0);
    c->min_score[static_cast<size_t>(j)] = best;
    if (!std::isfinite(best)) c->region[static_cast<size_t>(j)] = SpinRegion::kUnscored;
    else if (c->novel_begin < 0) c->novel_begin = j;
  }
  return c->novel_begin >= 0 ||
         Fail("no template has a slot in common with one min_gap + 1 or more before it", c);
}

// The first turn's end (F1), its detection score D itself, placed by the
// familiar level it also measures; the novel region ends gap before it (N2).
bool FirstTurnEnd(const SpinCalibrationOptions& options, int gap, SpinCalibration* c) {
  const int n = static_cast<int>(c->min_score.size());
  std::copy(c->min_score.begin(), c->min_score.end(), c->detection_score.begin());
  const TurnEnd first = DetectTurnEnd(c->detection_score, c->novel_begin, n, options, &c->filtered_score);
  if (first.detected < 0) {
    return Fail("no end of the first turn: the filtered score never fell below " +
                    Number(1.0 - options.descent_fraction) + " of the novel level",
                c);
  }
  c->novel_level = first.novel_level;
  if (first.detected + 2 * gap > n) {
    return Fail("the recording ends within " + std::to_string(2 * gap) +
                    " templates of the first turn's end: no familiar level to place it by",
                c);
  }
  std::vector<double> familiar_window;
  for (int j = first.detected + gap; j < first.detected + 2 * gap; ++j) {
    const double d = c->min_score[static_cast<size_t>(j)];
    if (std::isfinite(d)) familiar_window.push_back(d);
  }
  if (familiar_window.empty()) return Fail("no finite score after the first turn's end", c);
  c->familiar_level = Median(familiar_window);
  c->first_turn_end = PlaceTurnEnd(c->min_score, c->filtered_score, c->novel_begin, n, first.detected, gap,
                                   c->familiar_level, first.novel_level, options);
  if (c->first_turn_end < 0) return Fail("no line fits the descent at the end of the first turn", c);
  c->novel_end = c->first_turn_end - gap;
  return c->novel_end > c->novel_begin || Fail("the first turn is too short for min_gap: no novel region", c);
}

// The second turn's end (F2), against its own templates only (eq. 2 over the
// memory from F1 on); -1 when not found.
void SecondTurnEnd(const GappedMemory& memory, const SpinCalibrationOptions& options, int gap, SpinCalibration* c) {
  const int n = static_cast<int>(c->min_score.size());
  for (int j = c->first_turn_end; j < n; ++j) {
    c->detection_score[static_cast<size_t>(j)] = memory.MinScore(j, c->first_turn_end);
  }
  const TurnEnd second = DetectTurnEnd(c->detection_score, c->first_turn_end, n, options, &c->filtered_score);
  if (second.detected >= 0) {
    c->second_turn_end = PlaceTurnEnd(c->detection_score, c->filtered_score, c->first_turn_end, n, second.detected,
                                      gap, c->familiar_level, second.novel_level, options);
  }
}

// The scored templates' regions from the bounds found.
void AssignRegions(SpinCalibration* c) {
  const int n = static_cast<int>(c->region.size());
  for (int j = c->novel_begin; j < n; ++j) {
    SpinRegion& region = c->region[static_cast<size_t>(j)];
    if (region == SpinRegion::kUnscored) continue;
    if (j < c->novel_end) {
      region = SpinRegion::kNovel;
    } else if (j < c->first_turn_end) {
      region = SpinRegion::kApproach;
    } else if (c->second_turn_end >= 0) {
      region = j < c->second_turn_end ? SpinRegion::kFamiliar : SpinRegion::kAfter;
    }
  }
}

// Eqs 4-8 over the regions, and why the calibration failed if it did.
void Threshold(SpinCalibration* c) {
  c->threshold = ThresholdFromScores(c->min_score, c->novel_begin, c->novel_end, c->first_turn_end, c->second_turn_end);
  c->failed = c->threshold.failed;
  if (std::isnan(c->threshold.confidence)) {
    c->reason = "a region has no finite score";
  } else if (c->failed) {
    c->reason = "confidence " + Number(c->threshold.confidence) +
                " < 1: the familiar scores vary as much as novel and familiar differ; repeat the calibration";
  }
}

}  // namespace

SpinCalibration CalibrateFromSpins(const std::vector<SuperTemplate>& templates, const SpinCalibrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("spin calibration: " + why);
  const int gap = options.min_gap + 1;  // a template is compared with those at least this many back
  SpinCalibration c = Unscored(static_cast<int>(templates.size()));
  const GappedMemory memory(templates, gap);
  if (!ScoreAll(memory, &c) || !FirstTurnEnd(options, gap, &c)) return c;
  SecondTurnEnd(memory, options, gap, &c);
  AssignRegions(&c);
  if (c.second_turn_end < 0) {
    Fail("no end of the second turn: the filtered score over its own templates never fell below " +
             Number(1.0 - options.descent_fraction) + " of its novel level, or no line fits its descent",
         &c);
    return c;
  }
  Threshold(&c);
  return c;
}

}  // namespace wb
