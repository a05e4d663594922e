#include "whisker_model/sensor_faults.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/random.h"

namespace wb {
namespace {

using Verdict = SensorHealthMonitor::Verdict;
using Readings = std::array<std::array<int16_t, 3>, kNumWhiskers>;

constexpr int64_t kFrameNs = 10'000'000;  // 100 Hz

// A unit at rest at 12 bit: about 60 mT along z, 0.1 mT (1 LSB) of noise per axis.
std::array<int16_t, 3> NoisyRestReading(RandomStream& noise) {
  return {static_cast<int16_t>(std::lround(3.0 + noise.Gaussian())),
          static_cast<int16_t>(std::lround(-2.0 + noise.Gaussian())),
          static_cast<int16_t>(std::lround(612.0 + noise.Gaussian()))};
}

// Feeds `frames` readings (faulted by `injector` from its start) to a monitor;
// residuals are those of a healthy unit unless the raw reading is bad.
struct Monitored {
  SensorHealthMonitor monitor{SensorHealthOptions{}};
  int excluded = 0;
};
Monitored MonitorReadings(SensorFaultInjector& injector, int whisker, int frames, uint64_t seed = 3,
              double residual_when_drifted_mT = 0.1) {
  Monitored m;
  RandomStream noise(seed, "test/hall");
  for (int k = 0; k < frames; ++k) {
    Readings readings{};
    for (auto& r : readings) r = NoisyRestReading(noise);
    injector.Apply(k * kFrameNs, &readings);
    const auto& r = readings[static_cast<size_t>(whisker)];
    if (m.monitor.Observe(k * kFrameNs, r) != Verdict::kPlausible) {
      ++m.excluded;
      continue;
    }
    // Stand-in for the inverse model: a reading far from the rest field fits badly.
    const double residual = std::abs(r[2] - 612) > 20 ? residual_when_drifted_mT : 0.1;
    if (m.monitor.ObserveResidual(k * kFrameNs, residual) != Verdict::kPlausible) ++m.excluded;
  }
  return m;
}

TEST(SensorHealthMonitor, DeclaresNothingOnAHealthyNoisyUnit) {
  SensorFaultInjector none({}, 1327);
  const Monitored m = MonitorReadings(none, 5, 20000);
  EXPECT_TRUE(m.monitor.declarations().empty());
  EXPECT_EQ(m.excluded, 0);
}

TEST(SensorHealthMonitor, AFrozenUnitIsDeclaredAfterTwentyIdenticalReadingsAndStaysExcluded) {
  SensorFaultInjector injector(ParseSensorFaultPlan("frozen:5@1.0", 1), 1327);
  const Monitored m = MonitorReadings(injector, 5, 500);
  ASSERT_EQ(m.monitor.declarations().size(), 1u);
  EXPECT_EQ(m.monitor.declarations()[0].kind, "frozen");
  EXPECT_EQ(m.monitor.declarations()[0].stamp_ns, 119 * kFrameNs);  // frames 100..119 identical
  EXPECT_TRUE(m.monitor.faulty());
  EXPECT_EQ(m.excluded, 500 - 119);
}

TEST(SensorHealthMonitor, ZeroReadsAreExcludedAtOnceAndDeclaredAfterFive) {
  SensorFaultInjector injector(ParseSensorFaultPlan("zero:7@2", 1), 1327);
  const Monitored m = MonitorReadings(injector, 7, 300);
  ASSERT_EQ(m.monitor.declarations().size(), 1u);
  EXPECT_EQ(m.monitor.declarations()[0].kind, "zero");
  EXPECT_EQ(m.monitor.declarations()[0].stamp_ns, 204 * kFrameNs);
  EXPECT_EQ(m.excluded, 100);
}

TEST(SensorHealthMonitor, ALostArraySilencesItsEightUnitsAndNoOther) {
  SensorFaultInjector injector(ParseSensorFaultPlan("array:2@0.5", 1), 1327);
  for (int w : {15, 16, 23, 24}) {
    SensorFaultInjector fresh(injector.plan(), 1327);
    const Monitored m = MonitorReadings(fresh, w, 200);
    EXPECT_EQ(!m.monitor.declarations().empty(), w >= 16 && w < 24) << "whisker " << w;
  }
}

TEST(SensorHealthMonitor, SaturatedReadingsAreDeclaredAtTheFirstOne) {
  SensorFaultInjector injector(ParseSensorFaultPlan("saturated:9@0.3", 1), 1327);
  const Monitored m = MonitorReadings(injector, 9, 100);
  ASSERT_EQ(m.monitor.declarations().size(), 1u);
  EXPECT_EQ(m.monitor.declarations()[0].kind, "saturated");
  EXPECT_EQ(m.monitor.declarations()[0].stamp_ns, 30 * kFrameNs);
  EXPECT_EQ(m.excluded, 70);
}

TEST(SensorHealthMonitor, ADriftingMagnetIsDeclaredOnceItsResidualStaysImplausible) {
  SensorFaultPlan plan = ParseSensorFaultPlan("drift:4@1", 1);
  plan.faults[0].drift_per_s = 0.01;  // 1 %/s: the reading leaves the rest field by 20 LSB after ~3.3 s
  SensorFaultInjector injector(plan, 1327);
  const Monitored m = MonitorReadings(injector, 4, 1000, 3, /*residual_when_drifted_mT=*/5.0);
  ASSERT_EQ(m.monitor.declarations().size(), 1u);
  EXPECT_EQ(m.monitor.declarations()[0].kind, "implausible");
  EXPECT_GT(m.monitor.declarations()[0].stamp_ns, 400 * kFrameNs);
}

TEST(SensorHealthMonitor, AUnitRecoversAfterAHundredPlausibleReadings) {
  SensorHealthMonitor monitor{SensorHealthOptions{}};
  RandomStream noise(1, "test/hall");
  for (int k = 0; k < 5; ++k) monitor.Observe(k * kFrameNs, {0, 0, 0});
  ASSERT_TRUE(monitor.faulty());
  int k = 5;
  for (; monitor.faulty(); ++k) {
    if (monitor.Observe(k * kFrameNs, NoisyRestReading(noise)) == Verdict::kPlausible) {
      monitor.ObserveResidual(k * kFrameNs, 0.1);
    }
    ASSERT_LT(k, 1000);
  }
  EXPECT_EQ(k, 5 + 100);
}

TEST(SensorFaultInjector, DropsTheRequestedFractionOfFramesTheSameWayEveryTime) {
  SensorFaultInjector a(ParseSensorFaultPlan("dropped:0.1", 7), 1327);
  SensorFaultInjector b(ParseSensorFaultPlan("dropped:0.1", 7), 1327);
  int dropped = 0;
  for (int k = 0; k < 10000; ++k) {
    Readings r{};
    const bool kept = a.Apply(k * kFrameNs, &r);
    EXPECT_EQ(kept, b.Apply(k * kFrameNs, &r));
    dropped += !kept;
  }
  EXPECT_NEAR(dropped, 1000, 100);
}

TEST(SensorFaultPlan, ParsesEveryKindAndRejectsBadItemsWithTheReason) {
  const SensorFaultPlan plan = ParseSensorFaultPlan("frozen:12@30,zero:5,saturated:1@2.5,drift:63@0,array:7@1,dropped:0.02", 1);
  ASSERT_EQ(plan.faults.size(), 5u);
  EXPECT_EQ(plan.faults[0].kind, SensorFaultKind::kFrozen);
  EXPECT_EQ(plan.faults[0].target, 12);
  EXPECT_DOUBLE_EQ(plan.faults[0].start_s, 30.0);
  EXPECT_DOUBLE_EQ(plan.faults[1].start_s, 0.0);
  EXPECT_EQ(plan.faults[4].kind, SensorFaultKind::kArrayLost);
  EXPECT_DOUBLE_EQ(plan.dropped_frame_fraction, 0.02);
  for (const char* bad : {"melted:3", "frozen:64", "array:8", "zero:x@1", "zero:1@-2", "dropped:1.5", "frozen"}) {
    EXPECT_THROW(ParseSensorFaultPlan(bad, 1), std::invalid_argument) << bad;
  }
}

TEST(SensorFaultPlan, RandomFaultsFallOnDistinctCandidateWhiskersAndDependOnlyOnTheSeed) {
  const std::vector<int> candidates = {0, 1, 2, 3, 8, 9, 10, 11, 40, 41};
  const SensorFaultPlan a = MakeRandomSensorFaultPlan(5, 8, candidates, 2.5, 60.0);
  const SensorFaultPlan b = MakeRandomSensorFaultPlan(5, 8, candidates, 2.5, 60.0);
  ASSERT_EQ(a.faults.size(), 8u);
  std::set<int> targets;
  for (size_t i = 0; i < a.faults.size(); ++i) {
    EXPECT_EQ(a.faults[i].target, b.faults[i].target);
    EXPECT_DOUBLE_EQ(a.faults[i].start_s, b.faults[i].start_s);
    EXPECT_NE(std::find(candidates.begin(), candidates.end(), a.faults[i].target), candidates.end());
    EXPECT_GE(a.faults[i].start_s, 2.5);
    EXPECT_LT(a.faults[i].start_s, 60.0);
    targets.insert(a.faults[i].target);
  }
  EXPECT_EQ(targets.size(), 8u);
  EXPECT_THROW(MakeRandomSensorFaultPlan(5, 11, candidates, 2.5, 60.0), std::invalid_argument);
}

TEST(SensorFaultPlan, MastFaultsParseAndTheirSpecReadsBackToTheSamePlan) {
  const SensorFaultPlan plan = ParseSensorFaultPlan("broken:56@2.5,stuck:12,frozen:3@1.25", 1);
  ASSERT_EQ(plan.faults.size(), 3u);
  EXPECT_EQ(plan.faults[0].kind, SensorFaultKind::kBrokenMast);
  EXPECT_EQ(plan.faults[1].kind, SensorFaultKind::kStuckMast);
  EXPECT_TRUE(IsMechanical(plan.faults[0].kind));
  EXPECT_FALSE(IsMechanical(plan.faults[2].kind));
  EXPECT_EQ(SensorFaultPlanSpec(plan), "broken:56@2.5,stuck:12@0,frozen:3@1.25");
  const SensorFaultPlan again = ParseSensorFaultPlan(SensorFaultPlanSpec(plan), 1);
  ASSERT_EQ(again.faults.size(), plan.faults.size());
  for (size_t i = 0; i < plan.faults.size(); ++i) {
    EXPECT_EQ(again.faults[i].kind, plan.faults[i].kind);
    EXPECT_EQ(again.faults[i].target, plan.faults[i].target);
    EXPECT_EQ(again.faults[i].start_s, plan.faults[i].start_s);
  }
}

TEST(SensorFaultInjector, RefusesMastFaultsWhichOnlyASimulationCanProduce) {
  EXPECT_THROW(SensorFaultInjector(ParseSensorFaultPlan("broken:5@1", 1), 1327), std::invalid_argument);
  EXPECT_THROW(SensorFaultInjector(ParseSensorFaultPlan("stuck:5", 1), 1327), std::invalid_argument);
}

TEST(SensorFaultPlan, ARandomMastPlanCyclesTheGivenKindsOnDistinctWhiskers) {
  std::vector<int> candidates;
  for (int w = 0; w < 20; ++w) candidates.push_back(w);
  const SensorFaultPlan plan = MakeRandomSensorFaultPlan(
      3, 6, candidates, 2.5, 60.0, {SensorFaultKind::kBrokenMast, SensorFaultKind::kStuckMast});
  ASSERT_EQ(plan.faults.size(), 6u);
  std::set<int> whiskers;
  for (size_t i = 0; i < plan.faults.size(); ++i) {
    EXPECT_EQ(plan.faults[i].kind, i % 2 == 0 ? SensorFaultKind::kBrokenMast : SensorFaultKind::kStuckMast);
    whiskers.insert(plan.faults[i].target);
  }
  EXPECT_EQ(whiskers.size(), 6u);
}

}  // namespace
}  // namespace wb
