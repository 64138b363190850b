#pragma once

#include <deque>
#include <optional>
#include <utility>

#include "slam_core/fusion/InertialOdometryEkf2d.h"
#include "slam_core/fusion/PoseEkf2d.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/odometry/DifferentialDriveOdometryModel.h"
#include "slam_core/odometry/DriveKindDetector.h"
#include "slam_core/odometry/MecanumOdometryModel.h"
#include "slam_core/scan_matching/LidarOdometry.h"

namespace slamsim::core {

// Which model says how far to trust the wheels (docs/SLAM.md): the one named, or with `auto`
// the robot's drive when the run knows the robot (EkfOdometry::setDrive), else the drive
// DriveKindDetector tells from the odometry.
struct OdometryModelSettings {
  enum class Choice { kAuto, kMecanum, kDifferential };
  Choice model = Choice::kAuto;
  DifferentialDriveNoise differential;

  // The scenario keys of ekf_le's and ekf_lei's slam: section (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    f.choice("odometry_model", model,
             {{"auto", Choice::kAuto},
              {"mecanum", Choice::kMecanum},
              {"differential", Choice::kDifferential}});
    f.section("differential_noise", differential);
  }
};

struct EkfOdometrySettings {
  bool use_imu = false;  // ekf_lei: gyro and accelerometer drive the prediction
  InertialNoise imu;
  double icp_covariance_scale = 4.0;  // the ICP covariance is optimistic (correlated residuals)
  Eigen::Vector3d measurement_floor{0.002, 0.002, 0.002};  // sigma added to a match (m, m, rad)
  double gate = 1e9;  // Mahalanobis gate on matches; ICP already rejects what it cannot pair
  // The filters' scan matcher keeps pairing sparse wall samples point to point: without their
  // pull toward the last key scan's pose the matches no longer hold the fused wheels and IMU
  // back along a featureless corridor, and there the prediction runs ahead (ekf_lei along
  // office_corridor_slam's axis, seeds 7 and 1-3: 0.015, 0.040, 0.022, 0.029 m with them;
  // 0.044, 0.080, 0.038, 0.072 m without).
  LidarOdometrySettings lidar = [] {
    LidarOdometrySettings s;
    s.skip_sparse_surface_samples = false;
    return s;
  }();
  OdometryModelSettings odometry;
};

// `ekf_le` (laser + encoder) and `ekf_lei` (laser + encoder + IMU): loosely coupled EKF fusion
// as in the multi-sensor GMapping study this project implements.
//   ekf_le:  a pose filter (PoseEkf2d); wheel-odometry increments drive the prediction.
//   ekf_lei: a pose + body velocity + IMU bias filter (InertialOdometryEkf2d); the gyro and the
//            accelerometer drive the prediction and the wheels measure the displacement. Each
//            IMU sample is held until the next (zero-order hold), so the filter is propagated
//            to the exact time of every wheel and scan measurement before it is applied.
// In both, each scan is matched against the local map from the predicted pose and the matched
// pose, with its ICP covariance, is the measurement. Where the scene does not constrain the
// match (a corridor's axis) the covariance is large and the odometry carries the estimate.
class EkfOdometry {
 public:
  EkfOdometry(const Pose2& start, const EkfOdometrySettings& settings = {});

  // The robot's drive, when the run knows the robot (a simulated base): with odometry_model
  // `auto` it chooses the model instead of the odometry. Before the first increment.
  void setDrive(DriveKind drive);
  // The drive whose odometry model predicts now (Mecanum until `auto` has decided).
  DriveKind drive() const { return drive_.value_or(DriveKind::kMecanum); }

  // Wheel-odometry increment since the previous call, in the body frame of that call, ending
  // at `time`.
  void addOdometry(const Pose2& delta, double time);
  // One IMU sample (ekf_lei; ignored by ekf_le). Samples must come in time order.
  void addImu(const ImuSample& imu);
  // Scan measurement, de-skewed to its last beam (scan.time + the last beam's offset, the
  // filter's time); returns the posterior base pose.
  Pose2 correct(const LidarScan& scan, const Pose2& laser_in_base,
                const std::optional<Twist2>& base_velocity = {});

  Pose2 pose() const;
  Eigen::Matrix3d covariance() const;
  // ekf_lei's filter (body velocity, IMU biases); null for ekf_le.
  const InertialOdometryEkf2d* inertial() const { return inertial_ ? &*inertial_ : nullptr; }
  int rejected() const { return rejected_; }

 private:
  // ekf_lei: propagates the filter with the held IMU sample up to `time`.
  void propagateTo(double time);
  // ekf_lei: the gyro's bias-corrected turn accumulated up to `time` (interpolated).
  double turnAt(double time) const;
  // The model for this increment; `auto` without a known drive first shows it to the detector.
  const OdometryModel& odometryModel(const Pose2& delta);

  EkfOdometrySettings settings_;
  PoseEkf2d pose_ekf_;
  std::optional<InertialOdometryEkf2d> inertial_;
  std::optional<ImuSample> held_imu_;
  double filter_time_ = 0.0;
  double turn_ = 0.0;
  std::deque<std::pair<double, double>> turn_history_;  // (time, turn_)
  LidarOdometry matcher_;
  MecanumOdometryModel mecanum_;
  DifferentialDriveOdometryModel differential_;
  std::optional<DriveKind> drive_;  // named by the setting, given by the run, or detected
  DriveKindDetector detector_;
  int rejected_ = 0;
};

}  // namespace slamsim::core
