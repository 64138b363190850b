#include "slam_core/fusion/EkfOdometry.h"

#include <cmath>

namespace slamsim::core {
namespace {

constexpr double kStartSigma = 1e-3;  // the harness shares the start frame
constexpr double kTurnHistory = 1.0;  // s of gyro turn kept for de-skewing (a scan is shorter)

}  // namespace

EkfOdometry::EkfOdometry(const Pose2& start, const EkfOdometrySettings& settings)
    : settings_(settings),
      pose_ekf_(start, Eigen::Matrix3d::Identity() * kStartSigma * kStartSigma),
      matcher_(settings.lidar),
      differential_(settings.odometry.differential) {
  if (settings.use_imu) inertial_.emplace(start, kStartSigma, settings.imu);
  using Choice = OdometryModelSettings::Choice;
  if (settings.odometry.model == Choice::kMecanum) drive_ = DriveKind::kMecanum;
  if (settings.odometry.model == Choice::kDifferential) drive_ = DriveKind::kDifferential;
}

void EkfOdometry::setDrive(DriveKind drive) {
  if (settings_.odometry.model == OdometryModelSettings::Choice::kAuto) drive_ = drive;
}

const OdometryModel& EkfOdometry::odometryModel(const Pose2& delta) {
  if (!drive_) {
    detector_.add(delta);
    drive_ = detector_.decided();
  }
  if (drive() == DriveKind::kDifferential) return differential_;
  return mecanum_;
}

void EkfOdometry::addOdometry(const Pose2& delta, double time) {
  const Eigen::Matrix3d Q = odometryModel(delta).covariance(delta);
  if (!inertial_) {
    pose_ekf_.predict(delta, Q);
    return;
  }
  propagateTo(time);
  inertial_->updateWheelDisplacement(delta, Q.topLeftCorner<2, 2>());
}

void EkfOdometry::addImu(const ImuSample& imu) {
  if (!inertial_) return;
  if (held_imu_) {
    propagateTo(imu.time);
  } else {
    filter_time_ = imu.time;  // before the first sample there is nothing to propagate with
  }
  held_imu_ = imu;
}

void EkfOdometry::propagateTo(double time) {
  if (!held_imu_ || time <= filter_time_) return;
  const double dt = time - filter_time_;
  turn_ += (held_imu_->gyro.z() - inertial_->gyroBias()) * dt;
  inertial_->predict(held_imu_->gyro.z(), held_imu_->accel.head<2>(), dt);
  filter_time_ = time;
  turn_history_.emplace_back(time, turn_);
  while (turn_history_.size() > 2 && turn_history_.front().first < time - kTurnHistory) {
    turn_history_.pop_front();
  }
}

double EkfOdometry::turnAt(double time) const {
  if (turn_history_.empty()) return turn_;
  if (time <= turn_history_.front().first) return turn_history_.front().second;
  for (size_t i = 1; i < turn_history_.size(); ++i) {
    const auto& [t1, a1] = turn_history_[i];
    if (time <= t1) {
      const auto& [t0, a0] = turn_history_[i - 1];
      return a0 + (a1 - a0) * (time - t0) / (t1 - t0);
    }
  }
  return turn_history_.back().second;
}

Pose2 EkfOdometry::pose() const { return inertial_ ? inertial_->pose() : pose_ekf_.pose(); }

Eigen::Matrix3d EkfOdometry::covariance() const {
  return inertial_ ? inertial_->poseCovariance() : pose_ekf_.covariance();
}

Pose2 EkfOdometry::correct(const LidarScan& scan, const Pose2& laser_in_base,
                           const std::optional<Twist2>& base_velocity) {
  const double last_beam = scan.beam_time.empty() ? 0.0 : scan.beam_time.back();
  std::optional<Twist2> deskew_velocity = base_velocity;
  if (inertial_) {
    propagateTo(scan.time + last_beam);
    // De-skew with the filter's velocity and the gyro's mean rate over the scan: a Mecanum
    // base wobbles in yaw through roller slip the wheels never see, and a scan de-skewed with
    // the wheels' rate reads the heading of mid-scan (measured: 36 ms lag in a 62.5 ms scan).
    // The mean over the whole scan, not the last sample: the base vibrates on its rollers, and
    // one 5 ms sample of the rate says little about 60 ms of turning.
    if (held_imu_ && last_beam > 0.0) {
      const Eigen::Vector2d v = inertial_->velocity();
      const double rate = (turnAt(scan.time + last_beam) - turnAt(scan.time)) / last_beam;
      deskew_velocity = Twist2{v.x(), v.y(), rate};
    }
  }
  const IcpResult match = matcher_.match(scan, pose(), laser_in_base, deskew_velocity, last_beam);
  if (match.ok) {
    // The Hessian covariance is first-order and optimistic; a floor keeps the gate meaningful.
    Eigen::Matrix3d R = settings_.icp_covariance_scale * match.covariance;
    R.diagonal() += settings_.measurement_floor.cwiseProduct(settings_.measurement_floor);
    const bool accepted = inertial_ ? inertial_->updatePose(match.pose, R, settings_.gate)
                                    : pose_ekf_.update(match.pose, R, settings_.gate);
    if (!accepted) ++rejected_;
  }
  matcher_.commit(pose(), laser_in_base);
  return pose();
}

}  // namespace slamsim::core
