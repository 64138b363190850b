#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "slam_core/odometry/DifferentialDriveOdometryModel.h"

namespace slamsim::core {
namespace {

constexpr double kFloor = 1e-4 * 1e-4;  // the variance floor of testNoise() on every axis

DifferentialDriveNoise testNoise() {
  DifferentialDriveNoise n;
  n.alpha1 = 0.1;
  n.alpha2 = 0.02;
  n.alpha3 = 0.03;
  n.alpha4 = 0.004;
  n.lateral = 1.0;
  n.floor_xy = 1e-4;
  n.floor_yaw = 1e-4;
  return n;
}

void expectMatrixNear(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tolerance) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a(r, c), b(r, c), tolerance) << r << "," << c;
  }
}

// Turning on the spot: rot1 = 0, rot2 = theta, no translation. The heading's variance is
// alpha1 theta^2; the translation's, alpha4 theta^2, lies along the start heading; nothing
// sideways.
TEST(DifferentialDriveOdometryModelTest, PureRotation) {
  const DifferentialDriveOdometryModel model(testNoise());
  EXPECT_EQ(model.kind(), DriveKind::kDifferential);
  const double theta = 0.5;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.diagonal() << 0.004 * theta * theta, 0.0, 0.1 * theta * theta;
  expected.diagonal().array() += kFloor;
  expectMatrixNear(model.covariance({0.0, 0.0, theta}), expected, 1e-15);
  expectMatrixNear(model.covariance({0.0, 0.0, -theta}), expected, 1e-15);
}

// Driving straight by s: the translation's variance alpha3 s^2 along x; both rotations have
// alpha2 s^2, so the heading has 2 alpha2 s^2, and the sideways position only what the first
// rotation swings at the end of s: s^2 alpha2 s^2, correlated with the heading by s alpha2 s^2.
// Reversing by s is the same.
TEST(DifferentialDriveOdometryModelTest, PureTranslation) {
  const DifferentialDriveOdometryModel model(testNoise());
  const double s = 0.2, a2 = 0.02;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(0, 0) = 0.03 * s * s;
  expected(1, 1) = a2 * s * s * s * s;
  expected(1, 2) = expected(2, 1) = a2 * s * s * s;
  expected(2, 2) = 2.0 * a2 * s * s;
  expected.diagonal().array() += kFloor;
  expectMatrixNear(model.covariance({s, 0.0, 0.0}), expected, 1e-15);
  expected(1, 2) = expected(2, 1) = -a2 * s * s * s;  // the lever arm points backwards
  expectMatrixNear(model.covariance({-s, 0.0, 0.0}), expected, 1e-15);
}

// A sideways step is nothing a differential drive can do: it is neither rotation nor
// translation, only slip, trusted no more than `lateral` times itself.
TEST(DifferentialDriveOdometryModelTest, LateralSlip) {
  const DifferentialDriveOdometryModel model(testNoise());
  const double s = 0.02;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(1, 1) = s * s;
  expected.diagonal().array() += kFloor;
  expectMatrixNear(model.covariance({0.0, s, 0.0}), expected, 1e-15);
  DifferentialDriveNoise half = testNoise();
  half.lateral = 0.5;
  EXPECT_NEAR(DifferentialDriveOdometryModel(half).covariance({0.0, -s, 0.0})(1, 1),
              0.25 * s * s + kFloor, 1e-15);
  // Sideways drift while driving forward is slip too: 1 cm of it in 10 cm of travel.
  const Eigen::Matrix3d drifting = model.covariance({0.1, 0.01, 0.0});
  const Eigen::Matrix3d straight = model.covariance({0.1, 0.0, 0.0});
  EXPECT_NEAR(drifting(1, 1) - straight(1, 1), 0.01 * 0.01, 1e-12);
}

// Along an arc the base travels along the chord, at half the turn: within the headings it
// faced, so nothing is slip and the lateral weight does not matter. The decomposition is the
// one of table 5.6 (rot1 = rot2 = theta/2).
TEST(DifferentialDriveOdometryModelTest, ArcHasNoSlip) {
  const double radius = 2.0, theta = 0.1;
  const Pose2 arc{radius * std::sin(theta), radius * (1.0 - std::cos(theta)), theta};
  DifferentialDriveNoise no_slip = testNoise();
  no_slip.lateral = 0.0;
  const Eigen::Matrix3d Q = DifferentialDriveOdometryModel(testNoise()).covariance(arc);
  expectMatrixNear(Q, DifferentialDriveOdometryModel(no_slip).covariance(arc), 1e-18);
  const double t = std::hypot(arc.x, arc.y), r = theta / 2;
  const Eigen::Vector3d v(0.1 * r * r + 0.02 * t * t, 0.03 * t * t + 0.004 * 2 * r * r,
                          0.1 * r * r + 0.02 * t * t);
  Eigen::Matrix3d J;
  J << -t * std::sin(r), std::cos(r), 0, t * std::cos(r), std::sin(r), 0, 1, 0, 1;
  const Eigen::Matrix3d expected =
      J * v.asDiagonal() * J.transpose() + kFloor * Eigen::Matrix3d::Identity();
  expectMatrixNear(Q, expected, 1e-15);
}

// Every increment, even none at all, is uncertain by the floor: a reading repeated while the base
// moves says it stood still.
TEST(DifferentialDriveOdometryModelTest, StillReadingKeepsTheFloor) {
  DifferentialDriveNoise noise;
  noise.floor_xy = 0.005;
  noise.floor_yaw = 0.003;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.diagonal() << 0.005 * 0.005, 0.005 * 0.005, 0.003 * 0.003;
  expectMatrixNear(DifferentialDriveOdometryModel(noise).covariance({}), expected, 1e-18);
}

TEST(DifferentialDriveOdometryModelTest, CovarianceIsSymmetricAndPositive) {
  const DifferentialDriveOdometryModel model;
  for (const Pose2& d : {Pose2{0.05, 0.002, 0.03}, Pose2{-0.04, 0.01, -0.2}, Pose2{0.0, 0.0, 0.0},
                         Pose2{0.001, -0.03, 1.5}}) {
    const Eigen::Matrix3d Q = model.covariance(d);
    expectMatrixNear(Q, Q.transpose(), 1e-18);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Q).eigenvalues().minCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace slamsim::core
