#pragma once

#include <optional>

#include "slam_core/fusion/PoseEkf2d.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/pipelines/LidarOdometry.h"

namespace slamsim::core {

struct EkfOdometrySettings {
  bool use_gyro = false;              // ekf_lei: the gyro's yaw rate replaces the wheels' rotation
  double gyro_noise = 2e-3;           // rad/s per sample, prediction noise of the integrated rate
  double icp_covariance_scale = 4.0;  // the ICP covariance is optimistic (correlated residuals)
  Eigen::Vector3d measurement_floor{0.002, 0.002, 0.002};  // sigma added to a match (m, m, rad)
  double gate = 1e9;  // Mahalanobis gate on matches; ICP already rejects what it cannot pair
  LidarOdometrySettings lidar;
};

// `ekf_le` (laser + encoder) and `ekf_lei` (laser + encoder + IMU gyro): loosely coupled EKF
// fusion as in the multi-sensor GMapping study this project implements. Wheel odometry (and the
// gyro) drive the prediction; each scan is matched against the local map from the predicted
// pose and the matched pose, with its ICP covariance, is the measurement. Where the scene does
// not constrain the match (a corridor's axis) the covariance is large and odometry carries the
// estimate.
class EkfOdometry {
 public:
  EkfOdometry(const Pose2& start, const EkfOdometrySettings& settings = {});

  // Body-frame wheel-odometry increment since the previous call.
  void predictOdometry(const Pose2& delta);
  // One gyro sample (ekf_lei); dt since the previous sample.
  void predictGyro(const ImuSample& imu, double dt);
  // Scan measurement, de-skewed to its last beam (the filter's time); returns the posterior
  // base pose.
  Pose2 correct(const LidarScan& scan, const Pose2& laser_in_base,
                const std::optional<Twist2>& base_velocity = {});

  const Pose2& pose() const { return ekf_.pose(); }
  const Eigen::Matrix3d& covariance() const { return ekf_.covariance(); }
  int rejected() const { return rejected_; }

 private:
  EkfOdometrySettings settings_;
  PoseEkf2d ekf_;
  LidarOdometry matcher_;
  int rejected_ = 0;
};

}  // namespace slamsim::core
