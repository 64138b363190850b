// The spread of a weighted particle set, and when a run of small spreads counts as converged.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "slam_core/rbpf/ParticleConvergence.h"

namespace slamsim::core {
namespace {

// x = 0 with 0.75, x = 2 with 0.25: mean 0.5; headings 0.2 and -0.2 rad, equally far from 0,
// but weighted towards the first: atan2(0.5 sin 0.2, cos 0.2).
TEST(ParticleConvergenceTest, WeightedMeanPose) {
  const Pose2 m = weightedMeanPose({{0, 1, 0.2}, {2, 1, 0.2}}, {0.75, 0.25});
  EXPECT_NEAR(m.x, 0.5, 1e-12);
  EXPECT_NEAR(m.y, 1.0, 1e-12);
  EXPECT_NEAR(m.yaw, 0.2, 1e-12);
  EXPECT_NEAR(weightedMeanPose({{0, 0, 0.2}, {0, 0, -0.2}}, {0.75, 0.25}).yaw,
              std::atan2(0.5 * std::sin(0.2), std::cos(0.2)), 1e-12);
}

// The mean of headings either side of +-pi is pi, not 0.
TEST(ParticleConvergenceTest, WeightedMeanHeadingAcrossThePiWrap) {
  const Pose2 m = weightedMeanPose({{0, 0, M_PI - 0.1}, {0, 0, -M_PI + 0.1}}, {0.5, 0.5});
  EXPECT_NEAR(std::abs(m.yaw), M_PI, 1e-9);
}

TEST(ParticleConvergenceTest, TwoParticlesEquallyWeighted) {
  const ParticleSpread s = weightedSpread({{-0.1, 2.0, 0.5}, {0.1, 2.0, 0.5}}, {0.5, 0.5});
  EXPECT_NEAR(s.position, 0.1, 1e-12);
  EXPECT_NEAR(s.heading, 0.0, 1e-12);
}

TEST(ParticleConvergenceTest, AllWeightOnOneParticleHasNoSpread) {
  const ParticleSpread s =
      weightedSpread({{-0.1, 0.0, -1.0}, {0.1, 0.3, 1.0}, {5.0, 5.0, 3.0}}, {0.0, 1.0, 0.0});
  EXPECT_NEAR(s.position, 0.0, 1e-12);
  EXPECT_NEAR(s.heading, 0.0, 1e-12);
}

// Unequal weights: x = 0 with 0.75, x = 1 with 0.25: mean 0.25, variance
// 0.75 * 0.25^2 + 0.25 * 0.75^2 = 0.1875. Both axes count: a square of side 0.2 around its
// centre has RMS distance sqrt(0.1^2 + 0.1^2).
TEST(ParticleConvergenceTest, WeightedRmsDistanceFromTheWeightedMean) {
  EXPECT_NEAR(weightedSpread({{0, 0, 0}, {1, 0, 0}}, {0.75, 0.25}).position, std::sqrt(0.1875),
              1e-12);
  EXPECT_NEAR(weightedSpread({{0.9, 0.9, 0}, {1.1, 0.9, 0}, {0.9, 1.1, 0}, {1.1, 1.1, 0}},
                             {0.25, 0.25, 0.25, 0.25})
                  .position,
              std::sqrt(0.02), 1e-12);
}

TEST(ParticleConvergenceTest, HeadingSpreadAroundTheCircularMean) {
  EXPECT_NEAR(weightedSpread({{0, 0, 0.1}, {0, 0, -0.1}}, {0.5, 0.5}).heading, 0.1, 1e-12);
  EXPECT_NEAR(weightedSpread({{0, 0, 1.3}, {0, 0, 1.5}}, {0.5, 0.5}).heading, 0.1, 1e-12);
}

// Headings 0.05 either side of +-pi are 0.1 rad apart, not 2 pi - 0.1.
TEST(ParticleConvergenceTest, HeadingSpreadAcrossThePiWrapIsSmall) {
  const ParticleSpread s = weightedSpread({{0, 0, M_PI - 0.05}, {0, 0, -M_PI + 0.05}}, {0.5, 0.5});
  EXPECT_NEAR(s.heading, 0.05, 1e-9);
  const ParticleSpread three =
      weightedSpread({{0, 0, M_PI - 0.02}, {0, 0, -M_PI + 0.02}, {0, 0, M_PI}}, {0.25, 0.25, 0.5});
  EXPECT_NEAR(three.heading, std::sqrt(0.5 * 0.02 * 0.02), 1e-9);
}

ParticleSpread spreadOf(double position, double heading) { return {position, heading}; }

// Thresholds 3 cm / 0.02 rad, hold 1 s.
ConvergenceDetector detector() { return ConvergenceDetector(0.03, 0.02, 1.0); }

TEST(ParticleConvergenceTest, ConvergesAtTheStartOfARunLastingTheHold) {
  ConvergenceDetector d = detector();
  d.add(0.0, spreadOf(0.2, 0.1));
  d.add(0.5, spreadOf(0.01, 0.01));  // the run begins
  d.add(1.0, spreadOf(0.02, 0.015));
  d.add(1.4, spreadOf(0.02, 0.015));
  EXPECT_FALSE(d.convergedAt());  // 0.9 s into the run
  d.add(1.5, spreadOf(0.02, 0.015));
  ASSERT_TRUE(d.convergedAt());
  EXPECT_DOUBLE_EQ(*d.convergedAt(), 0.5);
  // Known once: a later divergence does not undo it.
  d.add(2.0, spreadOf(1.0, 1.0));
  d.add(4.0, spreadOf(0.0, 0.0));
  EXPECT_DOUBLE_EQ(*d.convergedAt(), 0.5);
}

TEST(ParticleConvergenceTest, ASampleAboveRestartsTheRun) {
  ConvergenceDetector d = detector();
  for (double t = 0.0; t < 0.85; t += 0.1) d.add(t, spreadOf(0.01, 0.01));
  d.add(0.9, spreadOf(0.01, 0.05));  // heading above its threshold
  for (double t = 1.0; t < 1.95; t += 0.1) d.add(t, spreadOf(0.01, 0.01));
  EXPECT_FALSE(d.convergedAt());
  d.add(2.0, spreadOf(0.01, 0.01));
  ASSERT_TRUE(d.convergedAt());
  EXPECT_DOUBLE_EQ(*d.convergedAt(), 1.0);
}

// Runs of 0.9 s separated by one sample above: never a full hold.
TEST(ParticleConvergenceTest, ShortRunsNeverConverge) {
  ConvergenceDetector d = detector();
  for (int run = 0; run < 10; ++run) {
    const double start = 2.0 * run;
    for (int k = 0; k <= 9; ++k) d.add(start + 0.1 * k, spreadOf(0.0, 0.0));
    d.add(start + 1.0, spreadOf(0.04, 0.0));  // position above its threshold
  }
  EXPECT_FALSE(d.convergedAt());
}

// "At or below": spreads equal to the thresholds count as converged.
TEST(ParticleConvergenceTest, ThresholdsAreInclusive) {
  ConvergenceDetector d = detector();
  d.add(3.0, spreadOf(0.03, 0.02));
  d.add(4.0, spreadOf(0.03, 0.02));
  ASSERT_TRUE(d.convergedAt());
  EXPECT_DOUBLE_EQ(*d.convergedAt(), 3.0);
}

TEST(ParticleConvergenceTest, ZeroHoldConvergesAtTheFirstSampleBelow) {
  ConvergenceDetector d(0.03, 0.02, 0.0);
  d.add(0.0, spreadOf(0.5, 0.0));
  EXPECT_FALSE(d.convergedAt());
  d.add(0.7, spreadOf(0.0, 0.0));
  ASSERT_TRUE(d.convergedAt());
  EXPECT_DOUBLE_EQ(*d.convergedAt(), 0.7);
}

}  // namespace
}  // namespace slamsim::core
