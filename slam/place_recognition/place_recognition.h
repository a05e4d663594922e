#pragma once

// Place recognition from the raw whisker fields and its self-calibration, after
// Jacobson, Chen and Milford, "Autonomous movement-driven place recognition
// calibration" [jacobson2013: secs. III-C to III-F, eqs. 1-9]:
//  - a super template is the normalised readings of a short window of frames
//    concatenated (Fig. 3), with a validity mask so a whisker excluded as
//    faulty in some frames simply takes no part in the comparison;
//  - the difference score of two templates is their mean absolute difference
//    (eq. 1), the best match the stored template with the lowest score (eq. 2),
//    familiar when that score is at most s_thresh (eq. 3);
//  - s_thresh and a confidence in it come from a recording of two full turns
//    on the spot (the `spin` track): the first turn is novel, the second
//    familiar (eqs 4-8), the ends of the turns found from the scores alone (eq. 9).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/fields.h"
#include "slam/estimator.h"

namespace wb {

// Slots per frame of a super template: every whisker the robot has (64, as in
// whisker_model, which slam/ may not include), three field axes each.
constexpr int kTemplateWhiskers = 64;
constexpr int kTemplateAxes = 3;
constexpr int kTemplateSlotsPerFrame = kTemplateWhiskers * kTemplateAxes;

struct SuperTemplateOptions {
  // Frames per template. 5 frames are 50 ms at 100 Hz: long enough that one
  // noisy frame weighs a fifth, short enough that the scene hardly moves
  // within it (1 cm at 0.2 m/s, 0.9 deg at the spin's 0.3 rad/s), so a
  // template still stands for one place and heading.
  int window_frames = 5;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(window_frames, "frames per template"));
  }
  bool IsValid(std::string* why) const;
};

// Fixed slots: slot (frame k of the window, oldest first, whisker w, axis a)
// is value_01[(k * kTemplateWhiskers + w) * kTemplateAxes + a]. valid[slot] is
// 1 where that whisker had a healthy reading in that frame, 0 where not (or
// the frame was before the first; value_01 is 0 there); float, not bool, so
// the score's inner loop is plain multiply-adds the compiler vectorises (a
// calibration compares millions of pairs). Both hold window_frames *
// kTemplateSlotsPerFrame slots.
struct SuperTemplate {
  int window_frames = 0;
  std::vector<float> value_01;
  std::vector<float> valid;
  int ValidSlots() const;
};

// The template of the last `window_frames` frames fed, frame by frame.
class SuperTemplateBuilder {
 public:
  // Throws std::invalid_argument for options that are not valid.
  explicit SuperTemplateBuilder(const SuperTemplateOptions& options = {});
  // One frame's readings (EstimatorFrame::readings). Throws
  // std::invalid_argument for a whisker index outside 0..kTemplateWhiskers-1.
  void AddFrame(const std::vector<NormalisedReading>& readings);
  // The window ending with the last frame fed; slots of frames not yet fed
  // (the first window_frames - 1 frames) are invalid.
  SuperTemplate Current() const;

 private:
  SuperTemplateOptions options_;
  std::vector<std::vector<NormalisedReading>> window_;  // ring of window_frames frames
  int64_t frames_fed_ = 0;
};

// Eq. 1: the mean absolute difference over the s slots valid in both. +infinity
// when no slot is valid in both (nothing to compare is never a match). Throws
// std::invalid_argument when the window lengths differ or a template's slots
// are not window_frames * kTemplateSlotsPerFrame.
double DifferenceScore(const SuperTemplate& a, const SuperTemplate& b);

struct TemplateMemoryOptions {
  // Templates stored last that a query is not compared with: consecutive
  // templates share frames and look alike, so without the gap every template
  // would be familiar to its predecessor. 100 templates are 1 s at 100 Hz,
  // 17 deg of the spin, 0.2 m of driving: well past the window and well inside a turn.
  int min_gap = 100;
  // Eq. 3: familiar when the best score is at most this. Set it from
  // SpinCalibration::s_thresh; the default 0 calls only identical templates familiar.
  double s_thresh = 0.0;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(min_gap, "templates stored last that a query is not compared with"));
    v(WB_FIELD(s_thresh, "highest best score that is familiar (eq. 3)"));
  }
  bool IsValid(std::string* why) const;
};

struct TemplateMatch {
  int index = -1;  // b of eq. 2 (storage order), -1 when no template is old enough
  double score = 0.0;  // d(b); +infinity when index is -1
  bool familiar = false;  // m of eq. 3
};

class TemplateMemory {
 public:
  // Throws std::invalid_argument for options that are not valid.
  explicit TemplateMemory(const TemplateMemoryOptions& options = {});
  // Eqs 2-3 against the stored templates but the most recent min_gap; ties go
  // to the oldest.
  TemplateMatch Match(const SuperTemplate& query) const;
  // Stores a template; returns its index.
  int Add(SuperTemplate t);
  int size() const { return static_cast<int>(templates_.size()); }
  const SuperTemplate& at(int index) const { return templates_.at(static_cast<size_t>(index)); }

 private:
  TemplateMemoryOptions options_;
  std::vector<SuperTemplate> templates_;
  std::vector<int> valid_slots_;  // of each template: bounds the score early
};

struct SpinCalibrationOptions {
  int min_gap = 100;  // as TemplateMemoryOptions::min_gap; the turn's end is found over this many templates
  // Eq. 9's k1: a time constant of k1 / (1 - k1) = 9 templates (0.09 s, 1.5 deg
  // of the spin) damps a single noisy score tenfold and delays little.
  double k1 = 0.9;
  // A turn has ended once the filtered score r fell to (1 - descent_fraction)
  // of the turn's novel level and stays there for min_gap + 1 templates (or
  // to the end): a real descent, which one noisy sample (moving r by 1 - k1 of
  // its jump), the end of a burst of novel templates (r returning to the novel
  // level) or a passing resemblance within the novel turn
  // (docs/place_recognition.md) cannot fake. 0.7: the true ends fall to the
  // noise floor, a tenth of the novel level and less.
  double descent_fraction = 0.7;
  // The turn's end is placed by a line fitted to the unfiltered scores of the
  // descent between these fractions of the way from the familiar to the
  // novel level (see CalibrateFromSpins): the middle of the descent, where
  // it is straight, clear of the novel scores' noise above and of the
  // rounding into the familiar noise floor below.
  double descent_fit_low = 0.2;
  double descent_fit_high = 0.8;

  template <class V>
  void Visit(V& v) {
    v(WB_FIELD(min_gap, "templates stored last that a query is not compared with"));
    v(WB_FIELD(k1, "eq. 9's filter constant"));
    v(WB_FIELD(descent_fraction, "fall of the filtered score from the novel level that ends a turn"));
    v(WB_FIELD(descent_fit_low, "lower end of the descent's fitted band, from familiar (0) to novel (1)"));
    v(WB_FIELD(descent_fit_high, "upper end of the descent's fitted band"));
  }
  bool IsValid(std::string* why) const;
};

// What each template of the recording was taken for.
enum class SpinRegion : uint8_t {
  kUnscored,  // the first min_gap + 1 templates: nothing old enough to compare with
  kNovel,     // first turn: [N1, N2)
  kApproach,  // the end of the first turn coming into the gap: scores fall, neither novel nor familiar
  kFamiliar,  // second turn: [F1, F2)
  kAfter,     // after the second turn
  kUndetermined,  // scored, but beyond the last turn end found
};
const char* SpinRegionName(SpinRegion region);

// Eqs 4-8: the threshold and the confidence in it from the minimum scores D.
struct SpinThreshold {
  double s_thresh = 0.0;      // eq. 4: max D over [F1, F2)
  double max_familiar = 0.0;  // eq. 6, MaxF
  double min_familiar = 0.0;  // eq. 7, MinF
  double min_novel = 0.0;     // eq. 8, MinN: min D over [N1, N2)
  // Eq. 5, C = (MinN - MaxF) / (MaxF - MinF). For MaxF == MinF the limit:
  // +infinity when MinN > MaxF, else 0. NaN when a region has no finite score.
  double confidence = 0.0;
  bool failed = true;  // C < 1 (paper III E: repeat the calibration) or NaN
};

// Over the finite D of the novel region [novel_begin, novel_end) and the
// familiar region [familiar_begin, familiar_end) (an infinite D compared
// nothing); eq. 7 reads F1 <= j <= F2, taken as [F1, F2) like eqs 4 and 6.
// Throws std::invalid_argument for bounds outside min_score.
SpinThreshold ThresholdFromScores(const std::vector<double>& min_score, int novel_begin, int novel_end,
                                  int familiar_begin, int familiar_end);

// Everything CalibrateFromSpins computed, per template index j (input order)
// so a caller can plot it (paper Figs 4 and 12; study/place_calibration.h writes it).
struct SpinCalibration {
  // D(j): the minimum difference score of template j against every earlier
  // template but the most recent min_gap (eq. 2's d(b)); +infinity for the first min_gap + 1.
  std::vector<double> min_score;
  // The score the turn detector filters: D(j) during the first turn, from F1
  // on the same against the second turn's own templates only (by then every
  // first-turn template is familiar, so D itself never rises again).
  std::vector<double> detection_score;
  // r(j) of eq. 9 over detection_score, restarted at F1; NaN where it is infinite.
  std::vector<double> filtered_score;
  std::vector<SpinRegion> region;
  // Region bounds as template indices; -1 when not found.
  int novel_begin = -1;  // N1
  int novel_end = -1;    // N2
  int first_turn_end = -1;   // F1: start of the familiar region
  int second_turn_end = -1;  // F2: end of the familiar region
  double novel_level = 0.0;     // median detection score of the first turn when its end was detected
  double familiar_level = 0.0;  // median D over min_gap + 1 templates starting min_gap + 1 after that detection
  // Over the regions found; all NaN (and failed) when they were not.
  SpinThreshold threshold;
  // threshold.failed, or the regions not found.
  bool failed = true;
  std::string reason;  // why it failed; empty when it did not
};

// Eqs 4-9 on the templates of a recording of two full turns on the spot,
// taken every frame from the start of the turning (templates of standing still
// before it would enter the novel region as near-zero scores).
//
// Turn end, from the scores alone: while a turn goes on, D stays at its novel
// level (the best match is the template min_gap + 1 back). Within min_gap + 1
// templates of the full turn, the turn's first templates are nearer in
// heading than that one, and D falls with the heading still to turn: linearly
// (the sum of absolute differences of a smooth field is first order in the
// shift), rounding off into the noise floor just before the full turn.
//  1. Detected at the first j where r(j) <= (1 - descent_fraction) times the
//     median detection score of the turn so far (its novel level; a median,
//     so a burst of novel templates does not raise it), once the turn has
//     min_gap + 1 scores, and r stays at or below that for min_gap + 1
//     templates (or to the end of the templates).
//  2. Placed by the descent: the detection scores d from where r last rose
//     (at most min_gap + 1 before the detection) to min_gap + 1 after it
//     that lie between descent_fit_low and descent_fit_high of the way from
//     the familiar level f to the novel level, the noise floor taken out as
//     sqrt(d^2 - f^2) (the score of a shift s under noise is about
//     sqrt(s^2 + f^2)), get a least-squares line; the full turn is where it reaches 0, where a
//     noise-free field would match exactly: nearer the full turn than the
//     first familiar score or the plain line's zero (slam/README.md).
// The familiar level is the median of D over the min_gap + 1 templates
// starting min_gap + 1 after the first detection (past the descent), and
// serves the second turn too (its score after its end is again a match one
// turn back). The second turn's end is found the same way over its own
// templates, from F1 on: an error in F1 carries over to F2. The novel region
// ends min_gap + 1 templates before F1, where the approach of the end begins.
// Throws std::invalid_argument for options that are not valid.
SpinCalibration CalibrateFromSpins(const std::vector<SuperTemplate>& templates,
                                   const SpinCalibrationOptions& options = {});

}  // namespace wb
