// KLD-sampling's particle counts against the figures of Fox 2003 and statistics tables, and
// the bins a pose sample occupies.
#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/rbpf/KldSampling.h"

namespace slamsim::core {
namespace {

// Table values (e.g. NIST/SEMATECH e-Handbook, tables of the normal and chi-square
// distributions), to the 4 decimals they print.
TEST(KldSamplingTest, NormalQuantileMatchesTheTable) {
  EXPECT_NEAR(normalUpperQuantile(0.01), 2.3263, 5e-5);
  EXPECT_NEAR(normalUpperQuantile(0.05), 1.6449, 5e-5);
  EXPECT_NEAR(normalUpperQuantile(0.5), 0.0, 1e-12);
}

TEST(KldSamplingTest, ChiSquareQuantileMatchesTheTable) {
  EXPECT_NEAR(chiSquareUpperQuantile(1, 0.01), 6.6349, 5e-5);
  EXPECT_NEAR(chiSquareUpperQuantile(10, 0.01), 23.2093, 5e-5);
  EXPECT_NEAR(chiSquareUpperQuantile(3, 0.001), 16.2662, 5e-5);
  EXPECT_NEAR(chiSquareUpperQuantile(100, 0.01), 135.8067, 5e-5);
}

// Wilson-Hilferty is a large-dof approximation: rough at 1 dof, within 0.5% at 100.
TEST(KldSamplingTest, WilsonHilfertyApproachesTheExactQuantileForLargeDof) {
  const double exact1 = chiSquareUpperQuantile(1, 0.01);
  const double approx1 = wilsonHilfertyUpperQuantile(1, 0.01);
  EXPECT_NEAR(approx1, 6.586, 1e-3);  // 6.635 exact: 0.7% low
  EXPECT_LT(approx1, exact1);
  for (int dof : {50, 100, 400}) {
    const double exact = chiSquareUpperQuantile(dof, 0.01);
    EXPECT_NEAR(wilsonHilfertyUpperQuantile(dof, 0.01) / exact, 1.0, 0.005) << dof;
  }
  // The relative error shrinks with the dof.
  const auto relative = [](int dof) {
    return std::abs(wilsonHilfertyUpperQuantile(dof, 0.01) / chiSquareUpperQuantile(dof, 0.01) -
                    1.0);
  };
  EXPECT_LT(relative(100), relative(2));
}

// n = ceil(chi2_{k-1, 1-delta} / (2 epsilon)).
TEST(KldSamplingTest, ParticleCountForKnownBinCounts) {
  // k = 2: 6.6349 / 0.1 = 66.35 -> 67; Wilson-Hilferty's 6.586 / 0.1 = 65.86 -> 66.
  EXPECT_EQ(kldParticleCount(2, 0.05, 0.01, false), 67);
  EXPECT_EQ(kldParticleCount(2, 0.05, 0.01, true), 66);
  // k = 11: 23.2093 / 0.1 = 232.09 -> 233.
  EXPECT_EQ(kldParticleCount(11, 0.05, 0.01, false), 233);
  // A looser bound needs fewer: epsilon 0.25 -> 23.2093 / 0.5 = 46.4 -> 47.
  EXPECT_EQ(kldParticleCount(11, 0.25, 0.01, false), 47);
}

TEST(KldSamplingTest, OneBinNeedsOneParticle) {
  EXPECT_EQ(kldParticleCount(1, 0.05, 0.01, false), 1);
  EXPECT_EQ(kldParticleCount(1, 0.05, 0.01, true), 1);
  EXPECT_EQ(kldParticleCount(0, 0.05, 0.01, false), 1);
}

TEST(KldSamplingTest, ParticleCountGrowsWithTheBins) {
  int previous = kldParticleCount(2, 0.05, 0.01, false);
  for (int k = 3; k <= 50; ++k) {
    const int n = kldParticleCount(k, 0.05, 0.01, false);
    EXPECT_GT(n, previous) << k;
    previous = n;
  }
}

TEST(KldSamplingTest, PoseBinsCountDistinctBins) {
  PoseBins bins(0.1, 10.0 * M_PI / 180);
  EXPECT_EQ(bins.occupied(), 0);
  EXPECT_TRUE(bins.add({0.01, 0.01, 0.01}));
  // Same 10 cm x 10 cm x 10 degree bin: not new.
  EXPECT_FALSE(bins.add({0.09, 0.09, 0.17}));
  EXPECT_FALSE(bins.add({0.05, 0.05, 0.0}));
  EXPECT_EQ(bins.occupied(), 1);
  // One step in each dimension.
  EXPECT_TRUE(bins.add({0.11, 0.05, 0.05}));
  EXPECT_TRUE(bins.add({0.05, 0.11, 0.05}));
  EXPECT_TRUE(bins.add({0.05, 0.05, 0.18}));
  EXPECT_EQ(bins.occupied(), 4);
  // Bins are floors: -0.01 is in the bin below 0, not the one at 0.
  EXPECT_TRUE(bins.add({-0.01, 0.05, 0.05}));
  EXPECT_FALSE(bins.add({-0.09, 0.05, 0.05}));
  EXPECT_TRUE(bins.add({0.05, 0.05, -0.01}));
  EXPECT_EQ(bins.occupied(), 6);
}

// Headings are binned after normalizeAngle ([-pi, pi)): the same heading written with another
// turn, and +pi (which normalises to -pi), land in the bin of their normalised value.
TEST(KldSamplingTest, PoseBinsWrapTheHeading) {
  const double bin_theta = 10.0 * M_PI / 180;
  PoseBins bins(0.1, bin_theta);
  EXPECT_TRUE(bins.add({0.05, 0.05, 1.0}));
  EXPECT_FALSE(bins.add({0.05, 0.05, 1.0 + 2 * M_PI}));
  EXPECT_FALSE(bins.add({0.05, 0.05, 1.0 - 4 * M_PI}));
  EXPECT_EQ(bins.occupied(), 1);

  EXPECT_TRUE(bins.add({0.05, 0.05, -M_PI + 0.01}));
  EXPECT_FALSE(bins.add({0.05, 0.05, M_PI}));          // normalises to -pi
  EXPECT_FALSE(bins.add({0.05, 0.05, -M_PI + 1e-9}));  // a hair above -pi
  EXPECT_FALSE(bins.add({0.05, 0.05, M_PI + 0.05}));   // -pi + 0.05
  EXPECT_EQ(bins.occupied(), 2);
  // Just below +pi is the top bin, a different one.
  EXPECT_TRUE(bins.add({0.05, 0.05, M_PI - 0.01}));
  EXPECT_FALSE(bins.add({0.05, 0.05, -M_PI - 0.01}));  // normalises to pi - 0.01
  EXPECT_EQ(bins.occupied(), 3);
}

}  // namespace
}  // namespace slamsim::core
