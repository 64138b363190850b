#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "slam_core/scan_matching/MotionPrior.h"

namespace slamsim::core {
namespace {

// A base turning on a circle: 1 m/s forward, 1 rad/s counter-clockwise, scans at 10 Hz.
constexpr double kScanPeriod = 0.1;

Pose2 truthAt(int scan) {
  const double t = scan * kScanPeriod;
  return {std::sin(t), 1.0 - std::cos(t), normalizeAngle(t)};
}

// The wheel odometry's frame is its own: the same motion seen from elsewhere.
Pose2 odometryAt(int scan) { return Pose2{5.0, -3.0, 2.0}.compose(truthAt(scan)); }

void expectPose(const Pose2& actual, const Pose2& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(normalizeAngle(actual.yaw - expected.yaw), 0.0, tolerance);
}

// Feeds scans 0..n-1 with the given odometry readings; the matcher is assumed to land on the
// truth each time. Returns each scan's prior.
std::vector<PriorPose> run(MotionPrior& prior, const std::vector<Pose2>& readings) {
  std::vector<PriorPose> out;
  for (size_t k = 0; k < readings.size(); ++k) {
    const int scan = static_cast<int>(k);
    out.push_back(prior.predict(scan * kScanPeriod, readings[k]));
    prior.commit(scan * kScanPeriod, truthAt(scan));
  }
  return out;
}

std::vector<Pose2> goodReadings(int n) {
  std::vector<Pose2> readings;
  for (int k = 0; k < n; ++k) readings.push_back(odometryAt(k));
  return readings;
}

TEST(MotionPriorTest, GoodOdometryStepsArePlacedFromTheLastScan) {
  MotionPrior prior;
  prior.reset(truthAt(0));
  const std::vector<PriorPose> priors = run(prior, goodReadings(20));
  for (size_t k = 1; k < priors.size(); ++k) {
    EXPECT_EQ(priors[k].source, PriorSource::kOdometry) << k;
    expectPose(priors[k].pose, truthAt(static_cast<int>(k)), 1e-9);
  }
  EXPECT_EQ(prior.staleReadings(), 0u);
  EXPECT_EQ(prior.rejectedReadings(), 0u);
}

TEST(MotionPriorTest, AStallGivesConstantVelocityThenTheCatchUpLandsWhereItBelongs) {
  std::vector<Pose2> readings = goodReadings(20);
  for (int k = 11; k <= 14; ++k) readings[k] = readings[10];  // frozen for four scans
  MotionPrior prior;
  prior.reset(truthAt(0));
  const std::vector<PriorPose> priors = run(prior, readings);
  for (int k = 11; k <= 14; ++k) {
    EXPECT_EQ(priors[k].source, PriorSource::kStaleOdometry) << k;
    // Constant velocity on a circle: a few mm off per scan, not the frozen reading's 0.1 m.
    expectPose(priors[k].pose, truthAt(k), 0.01);
  }
  // Scan 15's reading holds the motion of five scans: placed from scan 10, it is exact.
  EXPECT_EQ(priors[15].source, PriorSource::kOdometry);
  expectPose(priors[15].pose, truthAt(15), 1e-9);
  EXPECT_EQ(prior.staleReadings(), 4u);
  EXPECT_EQ(prior.rejectedReadings(), 0u);
}

TEST(MotionPriorTest, AnIsolatedSpikeIsReplacedAndTheNextReadingTrustedAgain) {
  std::vector<Pose2> readings = goodReadings(20);
  readings[12] = readings[12].compose({0.0, 0.0, 0.4});  // 23 degrees in one reading
  MotionPrior prior;
  prior.reset(truthAt(0));
  const std::vector<PriorPose> priors = run(prior, readings);
  EXPECT_EQ(priors[12].source, PriorSource::kRejectedOdometry);
  expectPose(priors[12].pose, truthAt(12), 0.01);
  EXPECT_EQ(priors[13].source, PriorSource::kOdometry);
  expectPose(priors[13].pose, truthAt(13), 1e-9);
  EXPECT_EQ(prior.rejectedReadings(), 1u);
}

TEST(MotionPriorTest, AnOdometryFrameThatJumpedForGoodIsTrustedFromTheNextReading) {
  std::vector<Pose2> readings = goodReadings(20);
  const Pose2 jump{0.6, 0.0, 0.5};
  for (int k = 12; k < 20; ++k) readings[k] = jump.compose(readings[k]);
  MotionPrior prior;
  prior.reset(truthAt(0));
  const std::vector<PriorPose> priors = run(prior, readings);
  EXPECT_EQ(priors[12].source, PriorSource::kRejectedOdometry);
  for (int k = 13; k < 20; ++k) {
    EXPECT_EQ(priors[k].source, PriorSource::kOdometry) << k;
    expectPose(priors[k].pose, truthAt(k), 1e-9);
  }
  EXPECT_EQ(prior.rejectedReadings(), 1u);
}

TEST(MotionPriorTest, ARobotAtRestRepeatsItsReadingWithoutBeingStale) {
  MotionPrior prior;
  prior.reset({1.0, 2.0, 0.5});
  for (int k = 0; k < 10; ++k) {
    const PriorPose p = prior.predict(k * kScanPeriod, Pose2{3.0, 4.0, 1.0});
    expectPose(p.pose, {1.0, 2.0, 0.5}, 1e-12);
    prior.commit(k * kScanPeriod, {1.0, 2.0, 0.5});
  }
  EXPECT_EQ(prior.staleReadings(), 0u);
}

TEST(MotionPriorTest, AfterALongGapAnyStepIsTaken) {
  std::vector<Pose2> readings = goodReadings(10);
  MotionPrior prior;
  prior.reset(truthAt(0));
  run(prior, readings);
  // Three seconds without data, then a reading 60 degrees and 0.4 m on: the robot may have
  // done that in the gap, and nothing says otherwise.
  const Pose2 moved = truthAt(9).compose({0.4, 0.0, 1.05});
  const Pose2 reading = Pose2{5.0, -3.0, 2.0}.compose(moved);
  const PriorPose p = prior.predict(0.9 + 3.0, reading);
  EXPECT_EQ(p.source, PriorSource::kOdometry);
  expectPose(p.pose, moved, 1e-9);
}

TEST(MotionPriorTest, WithoutOdometryTheVelocityCarriesOn) {
  MotionPrior prior;
  prior.reset(truthAt(0));
  for (int k = 0; k < 10; ++k) {
    prior.predict(k * kScanPeriod, std::nullopt);
    prior.commit(k * kScanPeriod, truthAt(k));
  }
  const PriorPose p = prior.predict(1.0, std::nullopt);
  EXPECT_EQ(p.source, PriorSource::kNoOdometry);
  expectPose(p.pose, truthAt(10), 0.01);
}

}  // namespace
}  // namespace slamsim::core
