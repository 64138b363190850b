#pragma once

#include <Eigen/Core>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// Noise of the IMU as the filter models it. Densities are continuous-time (per sqrt(Hz)) so the
// filter is independent of the IMU rate. On a Mecanum base the accelerometer's effective noise
// is dominated by roller vibration, not by the sensor's own density.
struct InertialNoise {
  double gyro_noise_density = 2e-3;       // rad/s/sqrt(Hz), de-weighted: see docs/SLAM.md
  double gyro_bias_walk = 2e-5;           // rad/s/sqrt(s)
  double accel_noise_density = 0.1;       // m/s^2/sqrt(Hz), vibration included
  double accel_bias_walk = 3e-3;          // m/s^2/sqrt(s)
  double initial_gyro_bias_sigma = 5e-3;  // rad/s, an uncalibrated MEMS gyro
  double initial_accel_bias_sigma = 0.1;  // m/s^2 (bias and floor tilt)
  double initial_velocity_sigma = 0.01;   // m/s

  // The scenario keys of slam.imu_noise (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("gyro_noise_density", gyro_noise_density, Range::positive());
    f("gyro_bias_walk", gyro_bias_walk, Range::positive());
    f("accel_noise_density", accel_noise_density, Range::positive());
    f("accel_bias_walk", accel_bias_walk, Range::positive());
    f("initial_gyro_bias_sigma", initial_gyro_bias_sigma, Range::nonNegative());
    f("initial_accel_bias_sigma", initial_accel_bias_sigma, Range::nonNegative());
  }
};

// Extended Kalman filter for a planar base with an IMU: state (x, y, yaw, body velocity vx, vy,
// gyro bias, accelerometer bias x, y) plus a clone of the pose at the last wheel measurement.
// The gyro and the accelerometer drive the prediction; wheel odometry measures the body-frame
// displacement since the clone, and a scan match the pose.
//
// Why the clone: the wheels measure a displacement over their interval, not a velocity at one
// instant. Treating their mean velocity as the current one lags the position by the interval
// on every speed change; comparing it with the filter's own displacement since the clone is
// exact in time (stochastic cloning). The velocity lives in the body frame, where the wheels
// measure it, so wheel updates do not pull the heading (a world-frame velocity state couples
// every wheel update to yaw and drifts it along a corridor).
class InertialOdometryEkf2d {
 public:
  static constexpr int kStates = 11;
  using Vector = Eigen::Matrix<double, kStates, 1>;
  using Matrix = Eigen::Matrix<double, kStates, kStates>;

  InertialOdometryEkf2d(const Pose2& initial, double pose_sigma, const InertialNoise& noise = {});

  // Integrates one IMU interval: the base turns at (gyro_z - bias) and accelerates at
  // (accel - bias) minus the rotating frame's term, over dt seconds. The IMU is assumed at the
  // base's vertical axis with the base's orientation, and the floor level.
  void predict(double gyro_z, const Eigen::Vector2d& accel_xy, double dt);
  // Wheel displacement since the previous call (x, y in the frame of the base at that call;
  // the yaw is not used: the gyro carries the heading) with covariance R. Clones the pose.
  void updateWheelDisplacement(const Pose2& delta, const Eigen::Matrix2d& R);
  // Full-pose measurement (a scan match); yaw innovation wrapped. Returns false and leaves the
  // state alone when the Mahalanobis distance exceeds `gate` (chi-square, 3 dof).
  bool updatePose(const Pose2& measured, const Eigen::Matrix3d& R, double gate = 1e9);

  Pose2 pose() const { return {x_(0), x_(1), x_(2)}; }
  Eigen::Vector2d velocity() const { return x_.segment<2>(3); }
  double gyroBias() const { return x_(5); }
  Eigen::Vector2d accelBias() const { return x_.segment<2>(6); }
  Eigen::Matrix3d poseCovariance() const { return P_.topLeftCorner<3, 3>(); }
  const Matrix& covariance() const { return P_; }

 private:
  template <int M>
  void applyUpdate(const Eigen::Matrix<double, M, 1>& innovation,
                   const Eigen::Matrix<double, M, kStates>& H,
                   const Eigen::Matrix<double, M, M>& R);
  void clonePose();

  InertialNoise noise_;
  Vector x_;
  Matrix P_;
};

}  // namespace slamsim::core
