#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SyntheticRoom.h"
#include "slam_core/fusion/EkfOdometry.h"

namespace slamsim::core {
namespace {

// ekf_lei holds each IMU sample until the next: a wheel measurement between samples is applied
// at its own time, with the filter propagated there.
TEST(EkfOdometryTest, EkfLeiPropagatesToTheMeasurementTime) {
  EkfOdometrySettings settings;
  settings.use_imu = true;
  EkfOdometry ekf({0.0, 0.0, 0.0}, settings);
  ImuSample imu;
  imu.time = 1.0;
  imu.gyro.z() = 0.2;
  ekf.addImu(imu);
  ekf.addOdometry({0.0, 0.0, 0.0}, 1.05);  // 50 ms later, no newer IMU sample
  EXPECT_NEAR(ekf.pose().yaw, 0.2 * 0.05, 1e-12);
  imu.time = 1.1;
  ekf.addImu(imu);
  EXPECT_NEAR(ekf.pose().yaw, 0.2 * 0.1, 1e-12);
  // ekf_le ignores the IMU.
  EkfOdometry plain({0.0, 0.0, 0.0});
  plain.addImu(imu);
  plain.addOdometry({0.1, 0.0, 0.01}, 1.0);
  EXPECT_NEAR(plain.pose().x, 0.1, 1e-12);
  EXPECT_NEAR(plain.pose().yaw, 0.01, 1e-12);
}

// The base turns on the spot at 0.5 rad/s while the wheels, slipping, report no motion (what a
// Mecanum base's roller slip does to them). The gyro sees the turn; ekf_lei de-skews each
// 0.1 s scan with the gyro's mean rate over it and tracks the heading (de-skewed with the
// wheels' zero rate instead, its scans are bent by 0.05 rad and the heading is off by 0.04).
// ekf_le, which has only the wheels, loses the turn altogether.
double headingErrorTurningOnTheSpot(bool use_imu) {
  EkfOdometrySettings settings;
  settings.use_imu = use_imu;
  const Pose2 start{3.0, 2.2, 0.0};
  EkfOdometry ekf(start, settings);
  const double rate = 0.5, turn_start = 0.3;  // rad/s, s
  auto yawAt = [&](double t) { return t < turn_start ? 0.0 : rate * (t - turn_start); };
  const double tick = 0.005, scan_period = 0.1;
  const int beams = 360;
  double worst = 0.0;
  for (int k = 0; k <= 400; ++k) {  // 2 s
    const double t = k * tick;
    ImuSample imu;
    imu.time = t;
    imu.accel.z() = 9.81;
    imu.gyro.z() = t < turn_start ? 0.0 : rate;
    ekf.addImu(imu);
    if (k % 4 == 0) ekf.addOdometry({0.0, 0.0, 0.0}, t);
    if (k > 0 && k % 20 == 0) {
      // A scan whose beams span the last 0.1 s, its last beam now.
      const double beam_period = scan_period / beams;
      const double scan_start = t - (beams - 1) * beam_period;
      const LidarScan scan = test::timedRoomScan(
          [&](int i) {
            return Pose2{start.x, start.y, yawAt(scan_start + i * beam_period)};
          },
          scan_start, beam_period, beams);
      const Pose2 pose = ekf.correct(scan, {}, Twist2{});
      worst = std::max(worst, std::abs(normalizeAngle(pose.yaw - yawAt(t))));
    }
  }
  return worst;
}

TEST(EkfOdometryTest, EkfLeiDeskewsWithTheGyroWhereTheWheelsSlip) {
  const double with_gyro = headingErrorTurningOnTheSpot(true);
  const double wheels_only = headingErrorTurningOnTheSpot(false);
  std::printf("worst heading error turning on the spot: ekf_lei %.5f rad, ekf_le %.5f rad\n",
              with_gyro, wheels_only);
  EXPECT_LT(with_gyro, 2e-3);
  EXPECT_GT(wheels_only, 5.0 * with_gyro);
}

// Which odometry model predicts: `auto` takes the robot's drive when the run gives it, else
// tells it from the increments (Mecanum until it has decided); a named model is kept whatever
// the run says. Seen in the prediction's covariance: a differential drive's sideways step is
// slip, trusted no more than itself, where the Mecanum model trusts a strafe to 4 %.
TEST(EkfOdometryTest, OdometryModelFromTheSettingTheRobotOrTheData) {
  auto ekfWith = [](OdometryModelSettings::Choice choice) {
    EkfOdometrySettings settings;
    settings.odometry.model = choice;
    return EkfOdometry({0.0, 0.0, 0.0}, settings);
  };
  using Choice = OdometryModelSettings::Choice;
  EkfOdometry detected = ekfWith(Choice::kAuto);
  EXPECT_EQ(detected.drive(), DriveKind::kMecanum);
  // 1.2 m straight ahead in 1 cm steps: no sideways travel, a differential drive.
  for (int i = 0; i < 120; ++i) detected.addOdometry({0.01, 0.0, 0.0}, 0.02 * i);
  EXPECT_EQ(detected.drive(), DriveKind::kDifferential);
  const double before = detected.covariance()(1, 1);
  detected.addOdometry({0.0, 0.05, 0.0}, 2.4);
  const double floor = DifferentialDriveNoise{}.floor_xy;
  EXPECT_NEAR(detected.covariance()(1, 1) - before, 0.05 * 0.05 + floor * floor, 1e-9);

  EkfOdometry told = ekfWith(Choice::kAuto);
  told.setDrive(DriveKind::kMecanum);
  for (int i = 0; i < 120; ++i) told.addOdometry({0.01, 0.0, 0.0}, 0.02 * i);
  EXPECT_EQ(told.drive(), DriveKind::kMecanum);
  const double mecanum_before = told.covariance()(1, 1);
  told.addOdometry({0.0, 0.05, 0.0}, 2.4);
  EXPECT_LT(told.covariance()(1, 1) - mecanum_before, 0.1 * 0.05 * 0.05);

  EkfOdometry named = ekfWith(Choice::kDifferential);
  named.setDrive(DriveKind::kMecanum);
  EXPECT_EQ(named.drive(), DriveKind::kDifferential);
  EkfOdometry mecanum = ekfWith(Choice::kMecanum);
  for (int i = 0; i < 120; ++i) mecanum.addOdometry({0.01, 0.0, 0.0}, 0.02 * i);
  EXPECT_EQ(mecanum.drive(), DriveKind::kMecanum);
}

}  // namespace
}  // namespace slamsim::core
