#include "slam_core/pipelines/EkfOdometry.h"

#include <cmath>

namespace slamsim::core {

EkfOdometry::EkfOdometry(const Pose2& start, const EkfOdometrySettings& settings)
    : settings_(settings),
      ekf_(start, Eigen::Matrix3d::Identity() * 1e-6),
      matcher_(settings.lidar) {}

void EkfOdometry::predictOdometry(const Pose2& delta) {
  Pose2 d = delta;
  Eigen::Matrix3d Q = mecanumOdometryCovariance(delta);
  if (settings_.use_gyro) {
    // The gyro integrates the rotation; the wheels give the translation only.
    d.yaw = 0.0;
    Q(2, 2) = 1e-12;
  }
  ekf_.predict(d, Q);
}

void EkfOdometry::predictGyro(const ImuSample& imu, double dt) {
  if (!settings_.use_gyro || dt <= 0.0) return;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  const double s = settings_.gyro_noise * dt;
  Q(2, 2) = s * s;
  ekf_.predict({0.0, 0.0, imu.gyro.z() * dt}, Q);
}

Pose2 EkfOdometry::correct(const LidarScan& scan, const Pose2& laser_in_base,
                           const std::optional<Twist2>& base_velocity) {
  const double last_beam = scan.beam_time.empty() ? 0.0 : scan.beam_time.back();
  const IcpResult match =
      matcher_.match(scan, ekf_.pose(), laser_in_base, base_velocity, last_beam);
  if (match.ok) {
    // Chi-square 3 dof at 99.9 %: a match far outside the prediction is a wrong match.
    // The Hessian covariance is first-order and optimistic; a floor keeps the gate meaningful.
    Eigen::Matrix3d R = settings_.icp_covariance_scale * match.covariance;
    R.diagonal() += settings_.measurement_floor.cwiseProduct(settings_.measurement_floor);
    if (!ekf_.update(match.pose, R, settings_.gate)) {
      ++rejected_;
    }
  }
  matcher_.commit(ekf_.pose(), laser_in_base);
  return ekf_.pose();
}

}  // namespace slamsim::core
