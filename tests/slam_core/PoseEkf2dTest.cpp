#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "slam_core/fusion/PoseEkf2d.h"

namespace slamsim::core {
namespace {

// Straight line, known increment noise: the covariance grows as the sum of the increments'
// covariances (heading fixed and certain, so no coupling), and a pose measurement combines
// with it as information adds: P+ = (P^-1 + R^-1)^-1.
TEST(PoseEkf2dTest, StraightLineCovarianceIsTheSumOfIncrementNoise) {
  PoseEkf2d ekf({0, 0, 0}, Eigen::Matrix3d::Zero());
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Q(0, 0) = 1e-4;
  Q(1, 1) = 4e-4;
  for (int i = 0; i < 50; ++i) ekf.predict({0.1, 0.0, 0.0}, Q);
  EXPECT_NEAR(ekf.pose().x, 5.0, 1e-12);
  EXPECT_NEAR(ekf.covariance()(0, 0), 50 * 1e-4, 1e-12);
  EXPECT_NEAR(ekf.covariance()(1, 1), 50 * 4e-4, 1e-12);
  EXPECT_NEAR(ekf.covariance()(2, 2), 0.0, 1e-15);
  const Eigen::Matrix3d R = Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal();
  Eigen::Matrix3d P = ekf.covariance();
  P(2, 2) = 1e-12;  // keep the expected inverse finite
  PoseEkf2d filter({5.0, 0.0, 0.0}, P);
  ASSERT_TRUE(filter.update({5.2, 0.1, 0.0}, R));
  const Eigen::Matrix3d expected = (P.inverse() + R.inverse()).inverse();
  EXPECT_NEAR(filter.covariance()(0, 0), expected(0, 0), 1e-9);
  EXPECT_NEAR(filter.covariance()(1, 1), expected(1, 1), 1e-9);
  // The mean moves by the gain: x + P/(P+R) * innovation.
  EXPECT_NEAR(filter.pose().x, 5.0 + 0.2 * P(0, 0) / (P(0, 0) + 0.01), 1e-9);
}

TEST(PoseEkf2dTest, HeadingUncertaintySpreadsIntoLateralPosition) {
  PoseEkf2d ekf({0, 0, 0}, Eigen::Vector3d(0, 0, 0.01).asDiagonal());
  ekf.predict({1.0, 0.0, 0.0}, Eigen::Matrix3d::Zero());
  // y = x * sin(yaw): var(y) = 1^2 * var(yaw).
  EXPECT_NEAR(ekf.covariance()(1, 1), 0.01, 1e-12);
  EXPECT_NEAR(ekf.covariance()(1, 2), 0.01, 1e-12);
}

TEST(PoseEkf2dTest, YawInnovationIsWrappedAndGateRejects) {
  PoseEkf2d ekf({0, 0, M_PI - 0.01}, Eigen::Matrix3d::Identity() * 0.01);
  ASSERT_TRUE(ekf.update({0, 0, -M_PI + 0.01}, Eigen::Matrix3d::Identity() * 0.01));
  EXPECT_NEAR(std::abs(ekf.pose().yaw), M_PI, 0.011);  // moved across +-pi, not through 0
  PoseEkf2d gated({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4);
  EXPECT_FALSE(gated.update({1.0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, 16.27));
  EXPECT_DOUBLE_EQ(gated.pose().x, 0.0);
}

}  // namespace
}  // namespace slamsim::core
