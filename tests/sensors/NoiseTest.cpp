#include <gtest/gtest.h>

#include <cmath>

#include "SensorTestSupport.h"
#include "sensors_sim/noise/ScalarNoise.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {
namespace {

using test::mean;
using test::stddev;

TEST(NoiseRngTest, StreamsDependOnSeedAndNameOnly) {
  core::SeededRng a(42, "lidar2d"), b(42, "lidar2d"), c(42, "imu"), d(43, "lidar2d");
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, c.next());
  EXPECT_NE(first, d.next());
}

TEST(NoiseRngTest, KnownFirstValuesPinTheSequenceAcrossPlatforms) {
  // Golden values of the stream (seed 1, "lidar2d"), recorded once: xoshiro256** and the
  // polar method use only integer and IEEE arithmetic, so every platform must give these
  // exact numbers. If they change, every recorded noise stream changes: a deliberate decision.
  core::SeededRng raw(1, "lidar2d");
  EXPECT_EQ(raw.next(), 0x606e15f2f6bd4594ULL);
  EXPECT_EQ(raw.next(), 0xc3cea0f723657efdULL);
  EXPECT_EQ(raw.next(), 0xe32d1afa6f8bb494ULL);
  core::SeededRng rng(1, "lidar2d");
  EXPECT_EQ(rng.uniform(), 0.3766797750638391);
  EXPECT_EQ(rng.gaussian(), 0.28415423309100502);
  EXPECT_EQ(rng.gaussian(), 0.41561011900049272);
}

TEST(NoiseRngTest, GaussianHasUnitMomentsOver200kSamples) {
  core::SeededRng rng(7, "test");
  std::vector<double> v(200000);
  for (double& x : v) x = rng.gaussian();
  EXPECT_NEAR(mean(v), 0.0, 0.01);
  EXPECT_NEAR(stddev(v), 1.0, 0.01);
  int beyond3 = 0;
  for (double x : v) beyond3 += std::abs(x) > 3.0;
  EXPECT_NEAR(beyond3 / 200000.0, 0.0027, 0.0006);  // tails of a normal, not a uniform sum
}

TEST(ScalarNoiseTest, WhiteNoiseBiasAndScale) {
  core::SeededRng rng(3, "scalar");
  ScalarNoiseSpec spec;
  spec.stddev = 0.5;
  spec.bias_mean = 2.0;
  spec.scale_factor = 0.1;
  ScalarNoise noise(spec, rng);
  std::vector<double> v(20000);
  for (double& x : v) x = noise.apply(10.0, 0.01);
  EXPECT_NEAR(mean(v), 11.0 + 2.0, 0.02);
  EXPECT_NEAR(stddev(v), 0.5, 0.025);
}

TEST(ScalarNoiseTest, GaussMarkovBiasIsStationaryWithItsCorrelation) {
  core::SeededRng rng(5, "gm");
  ScalarNoiseSpec spec;
  spec.dynamic_bias_stddev = 0.3;
  spec.dynamic_bias_correlation_time = 1.0;
  ScalarNoise noise(spec, rng);
  const double dt = 0.1;
  std::vector<double> v(200000);
  for (double& x : v) x = noise.apply(0.0, dt);
  EXPECT_NEAR(stddev(v), 0.3, 0.3 * 0.05);
  // Lag-one autocorrelation of an exactly discretised first-order process: exp(-dt / tau).
  double num = 0.0, den = 0.0;
  const double m = mean(v);
  for (size_t i = 1; i < v.size(); ++i) num += (v[i] - m) * (v[i - 1] - m);
  for (double x : v) den += (x - m) * (x - m);
  EXPECT_NEAR(num / den, std::exp(-dt), 0.01);
}

TEST(ScalarNoiseTest, RandomWalkVarianceGrowsLinearly) {
  // 2000 independent walks of 100 s each: the final bias has sigma = random_walk * sqrt(100).
  std::vector<double> finals;
  for (int k = 0; k < 2000; ++k) {
    core::SeededRng rng(k, "rw");
    ScalarNoiseSpec spec;
    spec.random_walk = 0.02;
    ScalarNoise noise(spec, rng);
    for (int i = 0; i < 1000; ++i) noise.apply(0.0, 0.1);
    finals.push_back(noise.bias());
  }
  EXPECT_NEAR(stddev(finals), 0.02 * 10.0, 0.2 * 0.05);
}

TEST(ScalarNoiseTest, QuantizationAndSaturation) {
  core::SeededRng rng(1, "q");
  ScalarNoiseSpec spec;
  spec.precision = 0.25;
  spec.max = 1.0;
  ScalarNoise noise(spec, rng);
  EXPECT_DOUBLE_EQ(noise.apply(0.61, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(noise.apply(0.63, 0.0), 0.75);
  EXPECT_DOUBLE_EQ(noise.apply(7.0, 0.0), 1.0);
}

}  // namespace
}  // namespace slamsim::sensors
