#include "slam/core/pose_graph_options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/slam/why_invalid.h"

namespace wb {
namespace core {
namespace {

double Sigma(const Eigen::Matrix3d& information, int axis) { return 1.0 / std::sqrt(information(axis, axis)); }

TEST(OdometryInformation, TheTranslationSigmasGrowWithTheTravel) {
  const Eigen::Matrix3d information = OdometryInformation(PoseGraphOptions{}, {0.5, 0.0, 0.0}, 0.5, 2.5, 0.0);
  EXPECT_NEAR(Sigma(information, 0), 0.06 * 0.5, 1e-12);
  EXPECT_NEAR(Sigma(information, 1), 0.01 * 0.5, 1e-12);
  EXPECT_EQ(information(0, 1), 0.0);
}

TEST(OdometryInformation, TheHeadingSigmaIsTheGyroScaleErrorOnTheTurnPlusTheBiasOverTheTime) {
  const Eigen::Matrix3d information = OdometryInformation(PoseGraphOptions{}, {0.0, 0.0, -0.2}, 0.0, 2.0, 0.0);
  EXPECT_NEAR(Sigma(information, 2), 0.015 * 0.2 + 2.4e-4 * 2.0, 1e-12);
}

TEST(OdometryInformation, TheBiasSigmaGrowsAsTheBiasWalks) {
  const double run_s = 3600.0;
  const Eigen::Matrix3d information = OdometryInformation(PoseGraphOptions{}, Se2{}, 0.0, 1.0, run_s);
  EXPECT_NEAR(Sigma(information, 2), std::sqrt(2.4e-4 * 2.4e-4 + 3.88e-5 * 3.88e-5 * run_s), 1e-12);
}

TEST(OdometryInformation, AStandingEdgeKeepsTheFloorSigmas) {
  const Eigen::Matrix3d information = OdometryInformation(PoseGraphOptions{}, Se2{}, 0.0, 0.0, 0.0);
  EXPECT_NEAR(Sigma(information, 0), 0.001, 1e-12);
  EXPECT_NEAR(Sigma(information, 1), 0.001, 1e-12);
  EXPECT_NEAR(Sigma(information, 2), 0.0005, 1e-12);
}

TEST(LoopCovariance, IsTheLoopSigmasSquared) {
  const Eigen::Matrix3d covariance = LoopCovariance(PoseGraphOptions{});
  EXPECT_DOUBLE_EQ(covariance(0, 0), 0.02 * 0.02);
  EXPECT_DOUBLE_EQ(covariance(1, 1), 0.02 * 0.02);
  EXPECT_DOUBLE_EQ(covariance(2, 2), 0.01 * 0.01);
  EXPECT_EQ(covariance(0, 2), 0.0);
}

TEST(PoseGraphOptions, TheDefaultsAreValid) { EXPECT_EQ(WhyInvalid(PoseGraphOptions{}), "valid"); }

TEST(PoseGraphOptions, RefusesANegativeSigmaAlong) {
  PoseGraphOptions o;
  o.odom_sigma_along_per_m = -0.06;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_along_per_m must not be negative, got -0.06");
}

TEST(PoseGraphOptions, RefusesANegativeSigmaAcross) {
  PoseGraphOptions o;
  o.odom_sigma_lateral_per_m = -0.01;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_lateral_per_m must not be negative, got -0.01");
}

TEST(PoseGraphOptions, RefusesANegativeSigmaPerRadian) {
  PoseGraphOptions o;
  o.odom_sigma_yaw_per_rad = -0.015;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_yaw_per_rad must not be negative, got -0.015");
}

TEST(PoseGraphOptions, RefusesANegativeBiasSigma) {
  PoseGraphOptions o;
  o.odom_sigma_yaw_per_s = -2.4e-4;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_yaw_per_s must not be negative, got -0.00024");
}

TEST(PoseGraphOptions, RefusesANegativeBiasWalk) {
  PoseGraphOptions o;
  o.odom_bias_walk_radps_per_sqrt_s = -1.0;
  EXPECT_EQ(WhyInvalid(o), "odom_bias_walk_radps_per_sqrt_s must not be negative, got -1");
}

TEST(PoseGraphOptions, RefusesATranslationFloorThatIsNotPositive) {
  PoseGraphOptions o;
  o.odom_sigma_floor_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_floor_m must be positive, got 0");
}

TEST(PoseGraphOptions, RefusesAHeadingFloorThatIsNotPositive) {
  PoseGraphOptions o;
  o.odom_sigma_floor_rad = 0.0;
  EXPECT_EQ(WhyInvalid(o), "odom_sigma_floor_rad must be positive, got 0");
}

TEST(PoseGraphOptions, RefusesALoopSigmaThatIsNotPositive) {
  PoseGraphOptions o;
  o.loop_sigma_m = 0.0;
  EXPECT_EQ(WhyInvalid(o), "loop_sigma_m must be positive, got 0");
}

TEST(PoseGraphOptions, RefusesALoopHeadingSigmaThatIsNotPositive) {
  PoseGraphOptions o;
  o.loop_sigma_rad = 0.0;
  EXPECT_EQ(WhyInvalid(o), "loop_sigma_rad must be positive, got 0");
}

TEST(PoseGraphOptions, RefusesANegativeHuberScale) {
  PoseGraphOptions o;
  o.loop_huber_scale = -2.0;
  EXPECT_EQ(WhyInvalid(o), "loop_huber_scale must not be negative, got -2");
}

TEST(PoseGraphOptions, RefusesANegativeNumberOfIterations) {
  PoseGraphOptions o;
  o.optimiser_iterations = -1;
  EXPECT_EQ(WhyInvalid(o), "optimiser_iterations must be at least 0, got -1");
}

}  // namespace
}  // namespace core
}  // namespace wb
