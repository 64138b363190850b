// 3D trajectory errors and cloud distances on synthetic fixtures with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "slam_core/eval/CloudDistance.h"
#include "slam_core/eval/Trajectory3dMetrics.h"

namespace slamsim::core {
namespace {

// A straight climb along +x rising 1 m per 10 m, one pose per metre of x, `length` m long.
std::vector<StampedPose3> climb(double length, double scale = 1.0, Eigen::Vector3d offset = {}) {
  std::vector<StampedPose3> poses;
  const Eigen::Quaterniond pitch(Eigen::AngleAxisd(-std::atan(0.1), Eigen::Vector3d::UnitY()));
  for (int i = 0; i <= static_cast<int>(length); ++i) {
    StampedPose3 p;
    p.time = i;
    p.position = scale * Eigen::Vector3d(i, 0.0, 0.1 * i) + offset;
    p.orientation = pitch;
    poses.push_back(p);
  }
  return poses;
}

TEST(Trajectory3dMetricsTest, PerfectEstimateHasNoError) {
  const auto truth = climb(150.0);
  const Trajectory3dErrors e = evaluateTrajectory3d(truth, truth);
  EXPECT_EQ(e.poses, truth.size());
  EXPECT_DOUBLE_EQ(e.ate_rmse, 0.0);
  EXPECT_NEAR(e.ate_rmse_aligned, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.end_error, 0.0);
  EXPECT_NEAR(e.distance, 150.0 * std::sqrt(1.01), 1e-9);
  EXPECT_NEAR(e.drift_per_100m, 0.0, 1e-12);
}

TEST(Trajectory3dMetricsTest, ConstantOffsetIsAteButNoDrift) {
  const auto truth = climb(150.0);
  const auto estimate = climb(150.0, 1.0, {0.0, 0.3, 0.4});
  const Trajectory3dErrors e = evaluateTrajectory3d(estimate, truth);
  EXPECT_NEAR(e.ate_rmse, 0.5, 1e-12);
  EXPECT_NEAR(e.ate_max, 0.5, 1e-12);
  EXPECT_NEAR(e.ate_rmse_aligned, 0.0, 1e-9);
  EXPECT_NEAR(e.end_error, 0.5, 1e-12);
  EXPECT_NEAR(e.error_rate, 0.5 / e.distance, 1e-15);
  EXPECT_NEAR(e.drift_per_100m, 0.0, 1e-9);
}

TEST(Trajectory3dMetricsTest, OnePercentScaleErrorDriftsOneMetrePerHundred) {
  const auto truth = climb(300.0);
  const auto estimate = climb(300.0, 1.01);
  const Trajectory3dErrors e = evaluateTrajectory3d(estimate, truth);
  // Every 100 m stretch comes out 1 m long; the end is 1 % of the way off.
  EXPECT_NEAR(e.drift_per_100m, 1.0, 1e-9);
  EXPECT_NEAR(e.error_rate, 0.01, 1e-12);
  EXPECT_NEAR(e.end_error, 0.01 * e.distance, 1e-9);
}

TEST(Trajectory3dMetricsTest, ShortPathsDriftOverTheirWholeLength) {
  const auto truth = climb(40.0);
  const Trajectory3dErrors e = evaluateTrajectory3d(climb(40.0, 1.02), truth);
  EXPECT_NEAR(e.drift_per_100m, 2.0, 1e-9);
}

TEST(Trajectory3dMetricsTest, MismatchedOrTinyTrajectoriesAreRejected) {
  EXPECT_THROW(evaluateTrajectory3d(climb(10.0), climb(11.0)), std::invalid_argument);
  EXPECT_THROW(evaluateTrajectory3d(climb(0.0), climb(0.0)), std::invalid_argument);
}

TEST(CloudDistanceTest, PointsAboveAPlaneOfReferencePointsAreTheirHeightAway) {
  std::vector<Eigen::Vector3d> reference;
  for (int x = -20; x <= 20; ++x) {
    for (int y = -20; y <= 20; ++y) reference.emplace_back(0.05 * x, 0.05 * y, 0.0);
  }
  std::vector<Eigen::Vector3d> cloud;
  for (int k = 0; k < 100; ++k) {
    // 95 points 1 cm above grid points, 5 points 30 cm above.
    cloud.emplace_back(0.05 * (k % 10), 0.05 * (k / 10), k < 95 ? 0.01 : 0.3);
  }
  const CloudDistances d = cloudToReferenceDistance(cloud, reference);
  EXPECT_EQ(d.points, 100u);
  EXPECT_NEAR(d.mean, (95 * 0.01 + 5 * 0.3) / 100.0, 1e-12);
  EXPECT_NEAR(d.p95, 0.01, 1e-12);
  EXPECT_EQ(cloudToReferenceDistance({}, reference).points, 0u);
  EXPECT_THROW(cloudToReferenceDistance(cloud, {}), std::invalid_argument);
}

}  // namespace
}  // namespace slamsim::core
