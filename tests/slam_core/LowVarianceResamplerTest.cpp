// Low-variance (systematic) resampling: unbiased draws, the floor/ceil property that makes its
// variance low, and the effective sample size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "slam_core/rbpf/LowVarianceResampler.h"

namespace slamsim::core {
namespace {

std::vector<size_t> countsOf(const std::vector<size_t>& chosen, size_t particles) {
  std::vector<size_t> counts(particles, 0);
  for (size_t i : chosen) ++counts.at(i);
  return counts;
}

// 7 draws per resampling, so no count*w is an integer and each draw's counts vary: over many
// resamplings (each its own stream) the totals must follow the weights. A resampler without
// the random offset gives 2000, 4000, 4000, 4000 instead of 1400, 2800, 4200, 5600; one that
// is off by one index fails as clearly.
TEST(LowVarianceResamplerTest, DrawsFollowTheWeightsChiSquare) {
  const std::vector<double> weights = {0.1, 0.2, 0.3, 0.4};
  constexpr size_t kPerDraw = 7;
  constexpr int kDraws = 2000;
  std::vector<double> totals(weights.size(), 0.0);
  for (int d = 0; d < kDraws; ++d) {
    SeededRng rng(static_cast<std::uint64_t>(d), "resampler-test");
    for (size_t i : lowVarianceResample(weights, kPerDraw, rng)) totals.at(i) += 1.0;
  }
  double chi2 = 0.0;
  for (size_t i = 0; i < weights.size(); ++i) {
    const double expected = weights[i] * kPerDraw * kDraws;
    chi2 += (totals[i] - expected) * (totals[i] - expected) / expected;
  }
  // The 99.9% point of chi-square with 3 dof. (Systematic resampling has less variance than a
  // multinomial one, so the statistic is usually far below it.)
  EXPECT_LT(chi2, 16.27) << totals[0] << " " << totals[1] << " " << totals[2] << " " << totals[3];
}

// Every index is drawn floor(count w) or ceil(count w) times, zero weights never, and the
// indices come sorted; over random weight vectors with zeros at the start, middle and end.
TEST(LowVarianceResamplerTest, EachIndexIsDrawnFloorOrCeilOfItsShare) {
  SeededRng weights_rng(7, "weights");
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> weights(23);
    for (double& w : weights) w = weights_rng.uniform() < 0.25 ? 0.0 : weights_rng.uniform();
    weights.front() = 0.0;
    weights.back() = 0.0;
    weights[11] = 0.0;
    weights[5] = 1.0;  // a positive sum
    double total = 0.0;
    for (double w : weights) total += w;
    const size_t count = 13 + static_cast<size_t>(trial % 40);
    SeededRng rng(static_cast<std::uint64_t>(trial), "resample");
    const std::vector<size_t> chosen = lowVarianceResample(weights, count, rng);
    ASSERT_EQ(chosen.size(), count);
    EXPECT_TRUE(std::is_sorted(chosen.begin(), chosen.end()));
    const std::vector<size_t> counts = countsOf(chosen, weights.size());
    for (size_t i = 0; i < weights.size(); ++i) {
      const double share = count * weights[i] / total;
      if (weights[i] == 0.0) {
        EXPECT_EQ(counts[i], 0u) << "trial " << trial << " index " << i;
        continue;
      }
      // A hair of slack for shares that are integers up to rounding.
      EXPECT_GE(static_cast<double>(counts[i]), std::floor(share - 1e-9)) << trial << " " << i;
      EXPECT_LE(static_cast<double>(counts[i]), std::ceil(share + 1e-9)) << trial << " " << i;
    }
  }
}

// Weights need not be normalised: scaling by a power of two (exact in floating point) gives the
// same draws from the same stream.
TEST(LowVarianceResamplerTest, UnnormalisedWeightsGiveTheSameDraws) {
  const std::vector<double> weights = {0.05, 0.3, 0.15, 0.5};
  std::vector<double> scaled;
  for (double w : weights) scaled.push_back(1024.0 * w);
  SeededRng a(3, "resample"), b(3, "resample");
  EXPECT_EQ(lowVarianceResample(weights, 10, a), lowVarianceResample(scaled, 10, b));
}

TEST(LowVarianceResamplerTest, OneHotWeightDrawsOnlyThatParticle) {
  SeededRng rng(1, "resample");
  EXPECT_EQ(lowVarianceResample({0.0, 0.0, 2.5, 0.0}, 5, rng),
            (std::vector<size_t>{2, 2, 2, 2, 2}));
}

TEST(LowVarianceResamplerTest, EmptyInputOrZeroCountDrawsNothing) {
  SeededRng rng(1, "resample");
  EXPECT_TRUE(lowVarianceResample({}, 5, rng).empty());
  EXPECT_TRUE(lowVarianceResample({0.5, 0.5}, 0, rng).empty());
}

TEST(LowVarianceResamplerTest, EffectiveSampleSizeKnownCases) {
  EXPECT_DOUBLE_EQ(effectiveSampleSize(std::vector<double>(40, 1.0 / 40)), 40.0);
  EXPECT_DOUBLE_EQ(effectiveSampleSize({0.0, 1.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(effectiveSampleSize({0.5, 0.5, 0.0, 0.0}), 2.0);
  EXPECT_NEAR(effectiveSampleSize({0.1, 0.2, 0.3, 0.4}), 1.0 / 0.3, 1e-12);
  EXPECT_EQ(effectiveSampleSize({}), 0.0);
}

}  // namespace
}  // namespace slamsim::core
