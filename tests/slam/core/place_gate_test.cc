#include "slam/core/place_gate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

// A node whose template is one frame of every whisker 0..7 reading 'field'
// (the gate's window of one frame), touching or not.
Node NodeReading(float field, bool touching, double travel_m) {
  PlaceGateOptions o;
  o.place_threshold = 1.0;
  o.place_window_frames = 1;
  PlaceGate gate(o);
  std::vector<NormalisedReading> readings;
  for (int w = 0; w < 8; ++w) readings.push_back({w, {field, field, field}});
  gate.AddFrame(readings);
  Node node;
  node.travel_m = travel_m;
  gate.Stamp(touching, &node);
  return node;
}

PlaceGateOptions Threshold(double place_threshold) {
  PlaceGateOptions o;
  o.place_threshold = place_threshold;
  return o;
}

TEST(PlaceGate, IsOffByDefault) {
  EXPECT_FALSE(PlaceGate(PlaceGateOptions{}).on());
  EXPECT_TRUE(PlaceGate(Threshold(0.01)).on());
}

TEST(PlaceGate, StampsANodeWithTheTemplateOfTheWindowEndingAtItsFrame) {
  const Node node = NodeReading(0.7f, true, 0.0);
  EXPECT_TRUE(node.place_touching);
  EXPECT_EQ(node.place_template.ValidSlots(), 8 * kTemplateAxes);
  EXPECT_FLOAT_EQ(node.place_template.value_01[0], 0.7f);
}

TEST(PlaceGate, ScoresTheBestPairOfTouchingTemplatesInTheTargetWindow) {
  // Target pass: nodes 0..2; the scan: nodes 3..4.
  const std::vector<Node> nodes = {NodeReading(0.2f, true, 0.0), NodeReading(0.5f, true, 0.25),
                                   NodeReading(0.6f, false, 0.5), NodeReading(0.55f, true, 10.0),
                                   NodeReading(0.9f, true, 10.25)};
  EXPECT_NEAR(PlaceScore(nodes, 3, 4, 1, LoopCandidateOptions{}), 0.05, 1e-6);  // 0.55 against 0.5
  LoopCandidateOptions narrow;
  narrow.loop_target_window_m = 0.1;  // the candidate, node 0, alone
  EXPECT_NEAR(PlaceScore(nodes, 3, 4, 0, narrow), 0.35, 1e-6);
}

TEST(PlaceGate, FindsNothingWithoutTouchingTemplatesOnBothSides) {
  const std::vector<Node> target_untouched = {NodeReading(0.5f, false, 0.0), NodeReading(0.5f, true, 10.0)};
  EXPECT_TRUE(std::isinf(PlaceScore(target_untouched, 1, 1, 0, LoopCandidateOptions{})));
  EXPECT_TRUE(PlaceGate(Threshold(1.0)).Rejects(target_untouched, 1, 1, 0, LoopCandidateOptions{}));
  const std::vector<Node> scan_untouched = {NodeReading(0.5f, true, 0.0), NodeReading(0.5f, false, 10.0)};
  EXPECT_TRUE(std::isinf(PlaceScore(scan_untouched, 1, 1, 0, LoopCandidateOptions{})));
}

TEST(PlaceGate, RejectsACandidateScoringAboveTheThreshold) {
  const std::vector<Node> nodes = {NodeReading(0.5f, true, 0.0), NodeReading(0.55f, true, 10.0)};
  EXPECT_TRUE(PlaceGate(Threshold(0.04)).Rejects(nodes, 1, 1, 0, LoopCandidateOptions{}));
  EXPECT_FALSE(PlaceGate(Threshold(0.06)).Rejects(nodes, 1, 1, 0, LoopCandidateOptions{}));
}

TEST(PlaceGateOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(PlaceGateOptions{}), "valid"); }

TEST(PlaceGateOptions, RefusesATemplateOfNoFrames) {
  PlaceGateOptions o;
  o.place_window_frames = 0;
  EXPECT_EQ(WhyInvalid(o), "place_window_frames must be at least 1, got 0");
}

}  // namespace
}  // namespace core
}  // namespace wb
