#pragma once

// Faults of the TLV493D units and of their I2C chain ([tlv493d-lib: issues #24, #25];
// [rm3-ros: Whiskers_MUX_node.cpp]), injected into raw readings, and the monitor that finds them from the
// readings alone, as a replay must: it never sees which faults were injected.
//
//   kind       what the unit returns                           found by
//   frozen     its reading at the fault's start, for ever       the same three values 20 frames running (12 bit
//              (ADC hang-up, "data freeze")                     only: in 8-bit fast mode a still mast legitimately
//                                                               repeats its reading, and the dataset has no FRM counter)
//   zero       0, 0, 0                                          any all-zero reading; declared after 5 (RM3 MAX_READS_ZEROS)
//   saturated  the field of a magnet come loose against the      an axis at the clip of the linear range (+-130 mT)
//              sensor, clipped at the linear range
//   drift      the field scaled by (1 - rate * t): the magnet    the inverse model's residual, once it exceeds the
//              losing polarisation (0.12 %/degC, [n45-vendor])   noise (small drifts pass unseen and bias the tip)
//   array      a multiplexer failing: its 8 units read 0         as zero, unit by unit
//
// Frames dropped whole (no Hall message) are a frame-level fault: see
// SensorFaultPlan::dropped_frame_fraction.
//
// Two faults are mechanical: the mast, not the unit, fails. They change what
// the mast does in the world, so the simulation applies them (Rm3Robot::
// ApplyMastFault) and the recording carries them; SensorFaultInjector refuses them.
//
//   broken     the hinge's spring is gone: the mast hangs loose    not from the readings: a loose mast reads as a
//              under gravity and swings with the chassis          plausible deflection (side masts hang 57 deg
//                                                                 off their rest direction, a false contact)
//   stuck      the hinge is seized: it holds any angle against     not from the readings: it reads as a mast that
//              less than its breakaway torque and stays where a    rests, or one held deflected
//              push leaves it

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "whisker_model/whisker_layout.h"

namespace wb {

enum class SensorFaultKind { kFrozen, kZero, kSaturated, kDrift, kArrayLost, kBrokenMast, kStuckMast };

// "frozen", "zero", "saturated", "drift", "array", "broken", "stuck"
std::string SensorFaultKindName(SensorFaultKind kind);
// Broken and stuck masts: simulated, not injected into readings.
bool IsMechanical(SensorFaultKind kind);

// The kinds a random plan cycles through by default: the four unit faults.
inline const std::vector<SensorFaultKind> kUnitFaultKinds = {SensorFaultKind::kFrozen, SensorFaultKind::kZero,
                                                             SensorFaultKind::kSaturated, SensorFaultKind::kDrift};

struct SensorFault {
  SensorFaultKind kind = SensorFaultKind::kFrozen;
  int target = 0;        // whisker index, or the array index for kArrayLost
  double start_s = 0.0;  // on the dataset's time base
  // kDrift: fraction of the field lost per second (default: 1 % per 10 s).
  double drift_per_s = 0.001;
};

struct SensorFaultPlan {
  std::vector<SensorFault> faults;
  double dropped_frame_fraction = 0.0;  // of frames whose Hall message never arrives
  uint64_t seed = 0;                    // which frames are dropped
  bool empty() const { return faults.empty() && dropped_frame_fraction == 0.0; }
};

// "kind:target@start_s[,...]" with kind frozen|zero|saturated|drift|array|broken|stuck,
// and "dropped:fraction"; e.g. "frozen:12@30,array:3@60,dropped:0.02". Throws
// std::invalid_argument naming the bad item and what is expected.
SensorFaultPlan ParseSensorFaultPlan(const std::string& spec, uint64_t seed);
// The plan as ParseSensorFaultPlan reads it back (start times to the millisecond).
std::string SensorFaultPlanSpec(const SensorFaultPlan& plan);

// Random faults start after the 2 s standstill at the start of every track
// (zeroing) and within the first minute, so that every track sees them.
inline constexpr double kRandomFaultEarliest_s = 2.5;
inline constexpr double kRandomFaultLatest_s = 60.0;

// `count` whisker faults on distinct whiskers drawn from `candidates`, kinds
// cycling through `kinds`, each starting at a seeded time in
// [earliest_s, latest_s]. Deterministic per seed.
SensorFaultPlan MakeRandomSensorFaultPlan(uint64_t seed, int count, const std::vector<int>& candidates,
                                          double earliest_s, double latest_s,
                                          const std::vector<SensorFaultKind>& kinds = kUnitFaultKinds);

// Applies a plan to one frame of readings, in stamp order.
class SensorFaultInjector {
 public:
  // `clip_lsb`: the linear range in LSB (HallSensorOptions linear_range_mT / lsb_mT).
  // Throws std::invalid_argument for a mechanical fault: those must be simulated.
  SensorFaultInjector(SensorFaultPlan plan, int clip_lsb);
  // Returns false when the whole frame is dropped.
  bool Apply(int64_t stamp_ns, std::array<std::array<int16_t, 3>, kNumWhiskers>* readings_lsb);
  const SensorFaultPlan& plan() const { return plan_; }

 private:
  SensorFaultPlan plan_;
  int clip_lsb_;
  std::vector<bool> started_;
  std::vector<std::array<int16_t, 3>> frozen_lsb_;
};

struct SensorHealthOptions {
  int zero_reads_to_fault = 5;  // RM3 driver: MAX_READS_ZEROS [rm3-ros: Whiskers_MUX_node.cpp]
  int frozen_frames_to_fault = 20;
  bool detect_frozen = true;  // off in 8-bit fast mode (see the table above)
  // Inverse-model residual beyond which a reading is implausible. Measured on
  // the healthy 40 s line dataset at 12 bit (every unit, every frame): bottom
  // masts max 0.50 mT, side masts in contact median 1.02, max 1.61 mT (their
  // fit is worse when deflected; docs/reliability.md). 3 mT is about twice the
  // healthy maximum; RunReplay doubles it in fast mode (p99 1.4 mT there).
  double implausible_residual_mT = 3.0;
  int implausible_frames_to_fault = 10;
  // A declared fault is cleared after this many plausible readings in a row.
  int healthy_frames_to_recover = 100;
  int clip_lsb = 1327;  // 130 mT / 0.098 mT

  // False, with the rule broken in *why (when why is not null), if a value is out of range.
  bool IsValid(std::string* why) const;
};

// One unit's health from its readings. Observe() the raw reading first; when
// it passes, invert it and ObserveResidual(), whose verdict is final. Use the
// reading only if both return kPlausible.
class SensorHealthMonitor {
 public:
  // kFaulty: a plausible reading excluded because the unit is declared faulty.
  enum class Verdict { kPlausible, kZero, kFrozen, kSaturated, kImplausible, kFaulty };
  // Throws std::invalid_argument for invalid options.
  explicit SensorHealthMonitor(const SensorHealthOptions& options);

  Verdict Observe(int64_t stamp_ns, const std::array<int16_t, 3>& reading_lsb);
  Verdict ObserveResidual(int64_t stamp_ns, double residual_norm_mT);

  // While declared faulty every reading is excluded, plausible or not.
  bool faulty() const { return faulty_; }
  // Every kind this unit was declared faulty for, in order, with the stamp.
  struct Declaration {
    std::string kind;
    int64_t stamp_ns = 0;
  };
  const std::vector<Declaration>& declarations() const { return declarations_; }
  int64_t excluded_readings() const { return excluded_; }

 private:
  Verdict Judge(Verdict verdict);
  void Declare(int64_t stamp_ns, const std::string& kind);

  SensorHealthOptions options_;
  std::array<int16_t, 3> previous_{};
  bool has_previous_ = false;
  int zero_run_ = 0, frozen_run_ = 0, implausible_run_ = 0, healthy_run_ = 0;
  bool faulty_ = false;
  std::vector<Declaration> declarations_;
  int64_t excluded_ = 0;
};

}  // namespace wb
