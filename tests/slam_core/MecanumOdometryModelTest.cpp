#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/odometry/MecanumOdometryModel.h"

namespace slamsim::core {
namespace {

// Strafing is trusted less than driving forward, and driving straight still grows the
// heading's uncertainty (roller wobble the wheels do not see).
TEST(MecanumOdometryModelTest, IncrementCovariance) {
  const MecanumOdometryModel model;
  EXPECT_EQ(model.kind(), DriveKind::kMecanum);
  const Eigen::Matrix3d forward = model.covariance({0.01, 0.0, 0.0});
  EXPECT_NEAR(std::sqrt(forward(0, 0)), 0.02 * 0.01 + 1e-4, 1e-15);
  EXPECT_NEAR(std::sqrt(forward(1, 1)), 0.01 * 0.01 + 1e-4, 1e-15);
  EXPECT_NEAR(std::sqrt(forward(2, 2)), 0.1 * 0.01 + 1e-4, 1e-15);
  const Eigen::Matrix3d strafe = model.covariance({0.0, 0.01, 0.0});
  EXPECT_GT(strafe(1, 1), forward(0, 0));
  const Eigen::Matrix3d turn = model.covariance({0.0, 0.0, 0.1});
  EXPECT_NEAR(std::sqrt(turn(2, 2)), 0.03 * 0.1 + 1e-4, 1e-15);
  EXPECT_EQ(turn(0, 1), 0.0);
}

}  // namespace
}  // namespace slamsim::core
