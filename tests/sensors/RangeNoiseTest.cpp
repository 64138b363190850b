#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sensors_sim/noise/RangeNoise.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {
namespace {

RangeNoiseSpec lidarSpec() {
  RangeNoiseSpec spec;
  spec.range_min = 0.15;
  spec.range_max = 12.0;
  return spec;
}

// The next draw of `rng` equals that of a fresh stream advanced by `draws` uniforms: what was
// drawn so far.
void expectDrawn(core::SeededRng& rng, int draws) {
  core::SeededRng twin(3, "range");
  for (int i = 0; i < draws; ++i) twin.uniform();
  EXPECT_EQ(rng.next(), twin.next());
}

TEST(RangeNoiseTest, OutOfRangeAndNoReturnAreNoReturnAndDrawNothing) {
  RangeNoiseSpec spec = lidarSpec();
  spec.sigma = 0.01;
  spec.dropout = 0.5;
  spec.outlier = 0.5;
  core::SeededRng rng(3, "range");
  EXPECT_TRUE(std::isinf(applyRangeNoise(spec, 0.1, rng)));
  EXPECT_TRUE(std::isinf(applyRangeNoise(spec, 12.5, rng)));
  EXPECT_TRUE(std::isinf(applyRangeNoise(spec, std::numeric_limits<double>::infinity(), rng)));
  expectDrawn(rng, 0);
}

// Without dropout and outliers the only draw is the Gaussian: r + bias + sigma(r) * g.
TEST(RangeNoiseTest, GaussianWithRangeDependentSigmaAndBias) {
  RangeNoiseSpec spec = lidarSpec();
  spec.sigma = 0.01;
  spec.sigma_per_m = 0.002;
  spec.bias = 0.03;
  core::SeededRng rng(3, "range"), twin(3, "range");
  const double g = twin.gaussian();
  EXPECT_EQ(applyRangeNoise(spec, 5.0, rng), 5.0 + 0.03 + (0.01 + 0.002 * 5.0) * g);
  EXPECT_EQ(rng.next(), twin.next());
}

TEST(RangeNoiseTest, NoiseFreeSpecGivesTheTruthAndDrawsNothing) {
  core::SeededRng rng(3, "range");
  EXPECT_EQ(applyRangeNoise(lidarSpec(), 4.321, rng), 4.321);
  expectDrawn(rng, 0);
}

TEST(RangeNoiseTest, DropoutAndOutlierDrawInThatOrder) {
  RangeNoiseSpec spec = lidarSpec();
  spec.dropout = 1e-300;  // drawn, never taken
  spec.outlier = 1.0;     // drawn and taken: U(range_min, r)
  core::SeededRng rng(3, "range"), twin(3, "range");
  twin.uniform();
  twin.uniform();
  const double u = twin.uniform();
  EXPECT_EQ(applyRangeNoise(spec, 8.0, rng), 0.15 + u * (8.0 - 0.15));
  expectDrawn(rng, 3);
  spec.dropout = 1.0;
  EXPECT_TRUE(std::isinf(applyRangeNoise(spec, 8.0, rng)));
}

TEST(RangeNoiseTest, PrecisionAndClampToTheLimits) {
  RangeNoiseSpec spec = lidarSpec();
  spec.precision = 0.25;
  spec.bias = 0.5;
  core::SeededRng rng(3, "range");
  EXPECT_EQ(applyRangeNoise(spec, 11.9, rng), 12.5);  // unclamped: a 3D lidar's point
  spec.clamp = true;
  EXPECT_EQ(applyRangeNoise(spec, 11.9, rng), 12.0);
  spec.bias = -0.5;
  EXPECT_EQ(applyRangeNoise(spec, 0.2, rng), 0.15);
}

}  // namespace
}  // namespace slamsim::sensors
