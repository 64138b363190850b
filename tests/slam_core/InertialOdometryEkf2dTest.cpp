#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "slam_core/fusion/InertialOdometryEkf2d.h"

namespace slamsim::core {
namespace {

constexpr double kDt = 0.005;  // a 200 Hz IMU

// Noise-free constant acceleration along the body x axis: v = a t, x = a t^2 / 2 (the Euler
// integration of position lags by a t dt / 2).
TEST(InertialOdometryEkf2dTest, IntegratesConstantAcceleration) {
  InertialOdometryEkf2d ekf({1.0, 2.0, M_PI / 2}, 1e-3);
  const int steps = 400;  // 2 s
  for (int i = 0; i < steps; ++i) ekf.predict(0.0, {0.5, 0.0}, kDt);
  const double t = steps * kDt;
  EXPECT_NEAR(ekf.velocity().x(), 0.5 * t, 1e-12);
  EXPECT_NEAR(ekf.velocity().y(), 0.0, 1e-12);
  // Heading +90 degrees: body x is world y.
  EXPECT_NEAR(ekf.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(ekf.pose().y, 2.0 + 0.25 * t * t, 0.5 * 0.5 * t * kDt + 1e-9);
}

// At rest with no measurements the covariance grows as the noise model says: velocity by the
// accelerometer density squared per second; heading by the gyro density squared per second
// plus the bias uncertainty integrated (sigma_b^2 T^2) and the bias walk (q_b T^3 / 3).
TEST(InertialOdometryEkf2dTest, CovarianceGrowsAsTheNoiseModelSays) {
  InertialNoise noise;
  const double pose_sigma = 1e-3;
  InertialOdometryEkf2d ekf({0.0, 0.0, 0.0}, pose_sigma, noise);
  const int steps = 2000;  // 10 s
  for (int i = 0; i < steps; ++i) ekf.predict(0.0, {0.0, 0.0}, kDt);
  const double T = steps * kDt;
  const auto& P = ekf.covariance();
  const double sv = noise.initial_velocity_sigma, na = noise.accel_noise_density;
  const double sba = noise.initial_accel_bias_sigma, qba = noise.accel_bias_walk;
  // v = v0 - b_a t + noise: var = sv^2 + na^2 T + sba^2 T^2 + qba^2 T^3 / 3.
  const double var_v = sv * sv + na * na * T + sba * sba * T * T + qba * qba * T * T * T / 3.0;
  EXPECT_NEAR(P(3, 3), var_v, 1e-3 * var_v);
  EXPECT_NEAR(P(4, 4), var_v, 1e-3 * var_v);
  const double ng = noise.gyro_noise_density, sbg = noise.initial_gyro_bias_sigma;
  const double qbg = noise.gyro_bias_walk;
  const double var_yaw =
      pose_sigma * pose_sigma + ng * ng * T + sbg * sbg * T * T + qbg * qbg * T * T * T / 3.0;
  EXPECT_NEAR(P(2, 2), var_yaw, 1e-3 * var_yaw);
  // Nothing moves, so heading and velocity stay uncorrelated with each other.
  EXPECT_NEAR(P(2, 3), 0.0, 1e-15);
}

// Driving a circle at constant speed: the accelerometer reads the centripetal force (0, w v)
// in the body frame, the body velocity stays (v, 0) and the pose follows the circle.
TEST(InertialOdometryEkf2dTest, FollowsACircleFromGyroAndCentripetalAcceleration) {
  const double v = 0.5, w = 0.5;  // radius 1 m
  // Quarter circle from heading +x, centred 1 m to the left of the start.
  InertialOdometryEkf2d circle({0.0, 0.0, 0.0}, 1e-3);
  // Reach the speed with a short straight acceleration first.
  const int ramp = 100;
  for (int i = 0; i < ramp; ++i) circle.predict(0.0, {v / (ramp * kDt), 0.0}, kDt);
  const Pose2 start = circle.pose();
  const int steps = static_cast<int>(std::round(M_PI / 2 / w / kDt));
  for (int i = 0; i < steps; ++i) circle.predict(w, {0.0, w * v}, kDt);
  const double turned = w * steps * kDt;  // about a quarter turn
  const double radius = v / w;
  EXPECT_NEAR(circle.velocity().x(), v, 1e-3);
  EXPECT_NEAR(circle.velocity().y(), 0.0, 1e-3);
  EXPECT_NEAR(circle.pose().yaw, turned, 1e-12);
  EXPECT_NEAR(circle.pose().x - start.x, radius * std::sin(turned), 2e-3);
  EXPECT_NEAR(circle.pose().y - start.y, radius * (1.0 - std::cos(turned)), 2e-3);
}

// A wheel displacement that disagrees with the inertial prediction moves position and
// velocity, not the heading: the body-frame measurement has no common-heading component (what
// remains is second order, from the turn within the interval).
TEST(InertialOdometryEkf2dTest, WheelDisplacementDoesNotPullTheHeading) {
  InertialOdometryEkf2d ekf({0.0, 0.0, 0.3}, 0.05);  // 3 degrees of heading uncertainty
  for (int i = 0; i < 50; ++i) ekf.predict(0.0, {0.2, 0.0}, kDt);
  const double yaw_before = ekf.pose().yaw;
  // The wheels say the base went sideways as well as forward.
  ekf.updateWheelDisplacement({0.005, 0.004, 0.0}, Eigen::Matrix2d::Identity() * 1e-8);
  EXPECT_NEAR(ekf.pose().yaw, yaw_before, 1e-6);
  EXPECT_GT(ekf.velocity().y(), 0.0);
}

// Standing still with a biased gyro: heading measurements (scan matches) teach the filter the
// bias, after which the heading stays put without them.
TEST(InertialOdometryEkf2dTest, EstimatesGyroBiasFromHeadingMeasurements) {
  InertialNoise noise;
  noise.initial_gyro_bias_sigma = 0.02;
  InertialOdometryEkf2d ekf({0.0, 0.0, 0.0}, 1e-3, noise);
  const double bias = 0.01;  // rad/s
  const Eigen::Matrix3d R = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
  for (int scan = 0; scan < 200; ++scan) {
    for (int i = 0; i < 12; ++i) ekf.predict(bias, {0.0, 0.0}, kDt);
    ASSERT_TRUE(ekf.updatePose({0.0, 0.0, 0.0}, R));
  }
  EXPECT_NEAR(ekf.gyroBias(), bias, 2e-4);
  for (int i = 0; i < 200; ++i) ekf.predict(bias, {0.0, 0.0}, kDt);  // 1 s
  EXPECT_NEAR(ekf.pose().yaw, 0.0, 5e-4);
}

// Standing still with a biased accelerometer: wheels that report no motion teach the filter
// the bias, and the velocity stays near zero.
TEST(InertialOdometryEkf2dTest, EstimatesAccelerometerBiasFromWheelDisplacement) {
  InertialOdometryEkf2d ekf({0.0, 0.0, 0.0}, 1e-3);
  const Eigen::Vector2d bias(0.05, -0.03);
  for (int wheel = 0; wheel < 1500; ++wheel) {  // 30 s of 50 Hz wheel measurements
    for (int i = 0; i < 4; ++i) ekf.predict(0.0, bias, kDt);
    ekf.updateWheelDisplacement({0.0, 0.0, 0.0}, Eigen::Matrix2d::Identity() * 1e-8);
  }
  EXPECT_NEAR(ekf.accelBias().x(), bias.x(), 2e-3);
  EXPECT_NEAR(ekf.accelBias().y(), bias.y(), 2e-3);
  EXPECT_NEAR(ekf.velocity().norm(), 0.0, 2e-3);
  EXPECT_NEAR(std::hypot(ekf.pose().x, ekf.pose().y), 0.0, 1e-3);
}

TEST(InertialOdometryEkf2dTest, PoseUpdateWrapsYawAndGateRejects) {
  InertialOdometryEkf2d ekf({0.0, 0.0, M_PI - 0.01}, 0.1);
  ASSERT_TRUE(ekf.updatePose({0.0, 0.0, -M_PI + 0.01}, Eigen::Matrix3d::Identity() * 0.01));
  EXPECT_NEAR(std::abs(ekf.pose().yaw), M_PI, 0.011);
  InertialOdometryEkf2d gated({0.0, 0.0, 0.0}, 1e-2);
  EXPECT_FALSE(gated.updatePose({1.0, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4, 16.27));
  EXPECT_DOUBLE_EQ(gated.pose().x, 0.0);
}

}  // namespace
}  // namespace slamsim::core
