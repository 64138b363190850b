// The improved proposal's Gaussian: fitted to a known Gaussian sampled on a grid it must give
// back that Gaussian's moments, and draws from it must have them.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "slam_core/rbpf/PoseGaussian.h"

namespace slamsim::core {
namespace {

// A full covariance: deviations 2 cm, 3 cm, 0.025 rad; correlations 0.5, -0.3, 0.2.
Eigen::Matrix3d knownCovariance() {
  const Eigen::Vector3d sigma(0.02, 0.03, 0.025);
  Eigen::Matrix3d correlation;
  correlation << 1.0, 0.5, -0.3,  //
      0.5, 1.0, 0.2,              //
      -0.3, 0.2, 1.0;
  return sigma.asDiagonal() * correlation * sigma.asDiagonal();
}

struct GridSamples {
  std::vector<Pose2> poses;
  std::vector<double> log_values;
  double cell_volume = 0.0;
};

// The log density of N(mean, covariance) at a grid of +-6 deviations per axis in steps of a
// quarter deviation. Summing a Gaussian over a lattice this fine gives its integral and moments
// to far below 1e-9 (Poisson summation: the error is about exp(-2 pi^2 16 lambda_min), lambda_min
// the smallest eigenvalue of the correlation matrix, ~0.45 here), and the +-6 deviation box
// leaves out ~1e-8 of the mass, so the tolerances below can be tight.
// `first_yaw_offset_positive` starts the grid at +6 deviations in heading instead of -6 (the
// fit measures headings from the first sample).
GridSamples gaussianOnGrid(const Pose2& mean, const Eigen::Matrix3d& covariance,
                           bool first_yaw_offset_positive = false) {
  const Eigen::Matrix3d information = covariance.inverse();
  const double log_norm = -0.5 * std::log(std::pow(2 * M_PI, 3) * covariance.determinant());
  const Eigen::Vector3d step = covariance.diagonal().cwiseSqrt() / 4.0;
  constexpr int kHalf = 24;
  GridSamples grid;
  grid.cell_volume = step.prod();
  for (int k = -kHalf; k <= kHalf; ++k) {
    const int kt = first_yaw_offset_positive ? -k : k;
    for (int i = -kHalf; i <= kHalf; ++i) {
      for (int j = -kHalf; j <= kHalf; ++j) {
        const Eigen::Vector3d d(i * step.x(), j * step.y(), kt * step.z());
        grid.poses.push_back({mean.x + d.x(), mean.y + d.y(), normalizeAngle(mean.yaw + d.z())});
        grid.log_values.push_back(log_norm - 0.5 * d.dot(information * d));
      }
    }
  }
  return grid;
}

void expectCovarianceNear(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected,
                          double relative) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double scale = std::sqrt(expected(r, r) * expected(c, c));
      EXPECT_NEAR(actual(r, c), expected(r, c), relative * scale) << r << "," << c;
    }
  }
}

TEST(PoseGaussianTest, FitRecoversAKnownGaussian) {
  const Pose2 mean{1.0, -0.5, 0.3};
  const Eigen::Matrix3d covariance = knownCovariance();
  const GridSamples grid = gaussianOnGrid(mean, covariance);
  const PoseGaussian g = fitPoseGaussian(grid.poses, grid.log_values);
  EXPECT_NEAR(g.mean.x, mean.x, 1e-9);
  EXPECT_NEAR(g.mean.y, mean.y, 1e-9);
  EXPECT_NEAR(g.mean.yaw, mean.yaw, 1e-9);
  expectCovarianceNear(g.covariance, covariance, 1e-6);
  // The values are a normalised density, so their sum times the cell volume is 1.
  EXPECT_NEAR(g.log_normaliser, -std::log(grid.cell_volume), 1e-6);
}

TEST(PoseGaussianTest, LogNormaliserIsTheLogOfTheSumOfTheValues) {
  const std::vector<Pose2> poses = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0.02}, {0.02, 0.01, -0.01}};
  const std::vector<double> log_values = {-1.0, -2.5, 0.3, -0.7};
  long double sum = 0.0L;
  for (double v : log_values) sum += std::exp(static_cast<long double>(v));
  EXPECT_NEAR(fitPoseGaussian(poses, log_values).log_normaliser, static_cast<double>(std::log(sum)),
              1e-12);
}

// Log-likelihoods of a scan are large negative numbers: exp() of them underflows, so the fit
// must work relative to the largest. Shifting every value moves log(eta) by the shift and
// nothing else.
TEST(PoseGaussianTest, VeryNegativeLogValuesDoNotUnderflow) {
  const Pose2 mean{1.0, -0.5, 0.3};
  GridSamples grid = gaussianOnGrid(mean, knownCovariance());
  const PoseGaussian reference = fitPoseGaussian(grid.poses, grid.log_values);
  for (double& v : grid.log_values) v -= 2000.0;
  const PoseGaussian shifted = fitPoseGaussian(grid.poses, grid.log_values);
  EXPECT_NEAR(shifted.log_normaliser, reference.log_normaliser - 2000.0, 1e-9);
  EXPECT_NEAR(shifted.mean.x, reference.mean.x, 1e-12);
  EXPECT_NEAR(shifted.mean.yaw, reference.mean.yaw, 1e-12);
  expectCovarianceNear(shifted.covariance, reference.covariance, 1e-9);
}

// A heading just below +pi with a deviation that puts samples on both sides of the wrap; the
// first sample sits on the -pi side. Averaging raw headings would give about 0.
TEST(PoseGaussianTest, HeadingAcrossThePiWrap) {
  const Pose2 mean{2.0, 1.0, M_PI - 0.01};
  Eigen::Matrix3d covariance = Eigen::Vector3d(1e-4, 1e-4, 9e-4).asDiagonal();
  covariance(0, 2) = covariance(2, 0) = 0.3 * 0.01 * 0.03;
  const GridSamples grid = gaussianOnGrid(mean, covariance, true);
  ASSERT_LT(grid.poses.front().yaw, 0.0);  // the reference heading is on the far side
  const PoseGaussian g = fitPoseGaussian(grid.poses, grid.log_values);
  EXPECT_NEAR(normalizeAngle(g.mean.yaw - mean.yaw), 0.0, 1e-9);
  EXPECT_GE(g.mean.yaw, -M_PI);
  EXPECT_LT(g.mean.yaw, M_PI);
  EXPECT_NEAR(g.mean.x, mean.x, 1e-9);
  expectCovarianceNear(g.covariance, covariance, 1e-6);
}

TEST(PoseGaussianTest, SingleSampleIsAPointMass) {
  const PoseGaussian g = fitPoseGaussian({{0.4, -0.2, 1.2}}, {-37.5});
  EXPECT_DOUBLE_EQ(g.mean.x, 0.4);
  EXPECT_DOUBLE_EQ(g.mean.y, -0.2);
  EXPECT_DOUBLE_EQ(g.mean.yaw, 1.2);
  EXPECT_TRUE(g.covariance.isZero(0.0));
  EXPECT_DOUBLE_EQ(g.log_normaliser, -37.5);
}

struct DrawMoments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // heading as an offset from the Gaussian's
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

DrawMoments drawMoments(const PoseGaussian& g, int draws, SeededRng& rng) {
  std::vector<Eigen::Vector3d> offsets;
  DrawMoments m;
  for (int i = 0; i < draws; ++i) {
    const Pose2 p = samplePoseGaussian(g, rng);
    EXPECT_GE(p.yaw, -M_PI);
    EXPECT_LT(p.yaw, M_PI);
    offsets.emplace_back(p.x - g.mean.x, p.y - g.mean.y, normalizeAngle(p.yaw - g.mean.yaw));
    m.mean += offsets.back();
  }
  m.mean /= draws;
  for (const Eigen::Vector3d& d : offsets) m.covariance += (d - m.mean) * (d - m.mean).transpose();
  m.covariance /= draws - 1;
  return m;
}

// 20000 draws: the sample mean is within 5 standard errors (sigma / sqrt(n)) of the mean, and
// each sample covariance entry within 5 of its standard errors (sqrt((S_ii S_jj + S_ij^2) / n)).
TEST(PoseGaussianTest, DrawsHaveTheGaussiansMoments) {
  PoseGaussian g;
  g.mean = {1.0, 2.0, M_PI - 0.005};  // the heading draws straddle the wrap
  g.covariance = knownCovariance();
  constexpr int kDraws = 20000;
  SeededRng rng(42, "pose-gaussian-test");
  const DrawMoments m = drawMoments(g, kDraws, rng);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(m.mean(r), 0.0, 5.0 * std::sqrt(g.covariance(r, r) / kDraws)) << r;
    for (int c = 0; c < 3; ++c) {
      const double se = std::sqrt(
          (g.covariance(r, r) * g.covariance(c, c) + g.covariance(r, c) * g.covariance(r, c)) /
          kDraws);
      EXPECT_NEAR(m.covariance(r, c), g.covariance(r, c), 5.0 * se) << r << "," << c;
    }
  }
}

// All samples on a line make a rank-one covariance, which has no Cholesky factor; the draws
// must still be numbers, on that line, spread along it. Rounding can even make an eigenvalue
// slightly negative.
TEST(PoseGaussianTest, RankDeficientCovarianceGivesFiniteDrawsOnItsLine) {
  const Eigen::Vector3d direction(0.01, 0.02, 0.005);
  PoseGaussian g;
  g.mean = {0.5, 0.5, 0.0};
  g.covariance = direction * direction.transpose() - 1e-16 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d unit = direction.normalized();
  SeededRng rng(5, "degenerate");
  double along_sum_squares = 0.0;
  constexpr int kDraws = 2000;
  for (int i = 0; i < kDraws; ++i) {
    const Pose2 p = samplePoseGaussian(g, rng);
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw));
    const Eigen::Vector3d d(p.x - g.mean.x, p.y - g.mean.y, p.yaw - g.mean.yaw);
    const double along = d.dot(unit);
    along_sum_squares += along * along;
    // Off the line only by the 1e-12 variance floor (a deviation of 1e-6).
    EXPECT_LT((d - along * unit).norm(), 1e-5);
  }
  EXPECT_NEAR(std::sqrt(along_sum_squares / kDraws), direction.norm(), 0.1 * direction.norm());
}

TEST(PoseGaussianTest, ZeroCovarianceDrawsTheMean) {
  PoseGaussian g;
  g.mean = {-1.0, 3.0, 2.0};
  SeededRng rng(9, "zero");
  for (int i = 0; i < 100; ++i) {
    const Pose2 p = samplePoseGaussian(g, rng);
    EXPECT_NEAR(p.x, g.mean.x, 1e-5);
    EXPECT_NEAR(p.y, g.mean.y, 1e-5);
    EXPECT_NEAR(p.yaw, g.mean.yaw, 1e-5);
  }
}

}  // namespace
}  // namespace slamsim::core
