#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "harness/faults/FaultInjector.h"

namespace slamsim::harness {
namespace {

Fault fault(FaultType type, double start, double end, const std::string& name = "f") {
  Fault f;
  f.name = name;
  f.type = type;
  f.start = start;
  f.end = end;
  if (type == FaultType::kLidarBlackout) f.sensor = "lidar2d";  // the reader's default
  return f;
}

FaultPlan planOf(std::initializer_list<Fault> faults) { return FaultPlan{faults}; }

core::LidarScan scanAt(double time) {
  core::LidarScan scan;
  scan.time = time;
  scan.ranges = {1.0, 2.0, core::LidarScan::kNoReturn, 3.0};
  return scan;
}

core::ImuSample imuAt(double time) {
  core::ImuSample s;
  s.time = time;
  s.gyro = {0.1, -0.2, 0.3};
  s.accel = {0.5, -0.5, 9.81};
  return s;
}

core::WheelEncoderSample encodersAt(double time, std::int64_t ticks) {
  core::WheelEncoderSample s;
  s.time = time;
  s.ticks = {ticks, ticks, ticks, ticks};
  s.ticks_per_rev = 1320;
  return s;
}

TEST(FaultInjectorTest, LidarBlackoutEmptiesScansInsideItsIntervalOnly) {
  FaultInjector faults(planOf({fault(FaultType::kLidarBlackout, 1.0, 2.0)}), 7);
  core::LidarScan before = scanAt(0.99), during = scanAt(1.0), after = scanAt(2.0);
  faults.lidarScan(before);
  faults.lidarScan(during);
  faults.lidarScan(after);
  EXPECT_EQ(before.ranges, scanAt(0.99).ranges);
  EXPECT_EQ(after.ranges, scanAt(2.0).ranges);
  for (double r : during.ranges) EXPECT_EQ(r, core::LidarScan::kNoReturn);
  EXPECT_EQ(faults.affected()[0], 1);
}

TEST(FaultInjectorTest, LidarBlackoutActsOnTheSensorItNames) {
  Fault f = fault(FaultType::kLidarBlackout, 0.0, 1.0);
  f.sensor = "lidar3d";
  FaultInjector faults(planOf({f}), 7);
  core::LidarScan scan = scanAt(0.5);
  faults.lidarScan(scan);
  EXPECT_EQ(scan.ranges, scanAt(0.5).ranges);
  core::PointCloud cloud;
  cloud.time = 0.5;
  cloud.points.resize(10);
  faults.lidarCloud(cloud);
  EXPECT_TRUE(cloud.points.empty());
}

TEST(FaultInjectorTest, ImuSpikesAddTheirMagnitudeWithARandomSignOnEveryAxis) {
  Fault f = fault(FaultType::kImuSpikes, 0.0, 10.0);
  f.probability = 1.0;
  f.gyro = 5.0;
  f.accel = 30.0;
  FaultInjector faults(planOf({f}), 7);
  std::set<double> gyro_offsets;
  for (int i = 0; i < 50; ++i) {
    core::ImuSample s = imuAt(0.01 * i);
    faults.imu(s);
    const core::ImuSample truth = imuAt(0.01 * i);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(std::abs(s.gyro[axis] - truth.gyro[axis]), 5.0, 1e-12);
      EXPECT_NEAR(std::abs(s.accel[axis] - truth.accel[axis]), 30.0, 1e-12);
      gyro_offsets.insert(std::round(s.gyro[axis] - truth.gyro[axis]));
    }
  }
  EXPECT_EQ(gyro_offsets, (std::set<double>{-5.0, 5.0}));
  EXPECT_EQ(faults.affected()[0], 50);
}

TEST(FaultInjectorTest, ImuSpikeRateFollowsItsProbability) {
  Fault f = fault(FaultType::kImuSpikes, 0.0, 1e6);
  f.probability = 0.1;
  f.gyro = 1.0;
  FaultInjector faults(planOf({f}), 7);
  for (int i = 0; i < 20000; ++i) {
    core::ImuSample s = imuAt(0.005 * i);
    faults.imu(s);
  }
  EXPECT_NEAR(static_cast<double>(faults.affected()[0]) / 20000.0, 0.1, 0.01);
}

TEST(FaultInjectorTest, SameSeedSameSpikesOtherNameOtherSpikes) {
  Fault f = fault(FaultType::kImuSpikes, 0.0, 100.0, "a");
  f.probability = 0.5;
  f.gyro = 1.0;
  Fault g = f;
  g.name = "b";
  FaultInjector one(planOf({f}), 7), two(planOf({f}), 7), other(planOf({g}), 7);
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    core::ImuSample a = imuAt(0.01 * i), b = imuAt(0.01 * i), c = imuAt(0.01 * i);
    one.imu(a);
    two.imu(b);
    other.imu(c);
    EXPECT_EQ(a.gyro, b.gyro);
    if (a.gyro != c.gyro) ++differ;
  }
  EXPECT_GT(differ, 50);
}

TEST(FaultInjectorTest, ImuSaturationClipsEachAxis) {
  Fault f = fault(FaultType::kImuSaturation, 0.0, 1.0);
  f.gyro_limit = 0.15;
  f.accel_limit = 8.0;
  FaultInjector faults(planOf({f}), 7);
  core::ImuSample s = imuAt(0.5);
  faults.imu(s);
  EXPECT_EQ(s.gyro, Eigen::Vector3d(0.1, -0.15, 0.15));
  EXPECT_EQ(s.accel, Eigen::Vector3d(0.5, -0.5, 8.0));
}

TEST(FaultInjectorTest, EncoderSlipScalesOneWheelsIncrementsAndTheOffsetStays) {
  Fault f = fault(FaultType::kEncoderSlip, 1.0, 2.0);
  f.wheel = FaultWheel::kFrontLeft;
  f.slip = 0.5;
  FaultInjector faults(planOf({f}), 7);
  // 100 ticks per sample; samples at 0, 0.5, ..., 3.0 s; slip applies to the increments of
  // the samples stamped 1.0 and 1.5 s.
  std::vector<core::WheelEncoderSample> out;
  for (int i = 0; i <= 6; ++i) {
    core::WheelEncoderSample s = encodersAt(0.5 * i, 100 * i);
    faults.encoders(s);
    out.push_back(s);
  }
  EXPECT_EQ(out[1].ticks[0], 100);
  EXPECT_EQ(out[2].ticks[0], 250);
  EXPECT_EQ(out[3].ticks[0], 400);
  EXPECT_EQ(out[6].ticks[0], 700);  // 100 ticks of slip stay in the count
  for (const auto& s : out) EXPECT_EQ(s.ticks[1], s.ticks[3]);
  EXPECT_EQ(out[6].ticks[1], 600);
}

TEST(FaultInjectorTest, StuckEncoderFreezesAndResumesFromWhereItStopped) {
  Fault f = fault(FaultType::kEncoderStuck, 1.0, 2.0);
  f.wheel = FaultWheel::kRearRight;
  FaultInjector faults(planOf({f}), 7);
  std::vector<std::int64_t> rear_right;
  for (int i = 0; i <= 6; ++i) {
    core::WheelEncoderSample s = encodersAt(0.5 * i, 100 * i);
    faults.encoders(s);
    rear_right.push_back(s.ticks[3]);
    EXPECT_EQ(s.ticks[0], 100 * i);
  }
  EXPECT_EQ(rear_right, (std::vector<std::int64_t>{0, 100, 100, 100, 200, 300, 400}));
}

TEST(FaultInjectorTest, StationOutlierMovesThePointAlongTheLineOfSight) {
  Fault f = fault(FaultType::kTotalStationOutliers, 0.0, 1.0);
  f.probability = 1.0;
  f.magnitude = 0.5;
  FaultInjector faults(planOf({f}), 7);
  const Eigen::Vector3d station(1.0, 1.0, 1.5);
  core::TotalStationObservation o;
  o.time = 0.5;
  o.target = "prism";
  o.slope_distance = 5.0;
  o.position = station + Eigen::Vector3d(3.0, 4.0, 0.0);
  ASSERT_TRUE(faults.totalStation(o, station));
  const double moved = (o.position - station).norm();
  EXPECT_NEAR(std::abs(moved - 5.0), 0.5, 1e-12);
  EXPECT_NEAR(o.slope_distance, moved, 1e-12);
  EXPECT_NEAR((o.position - station).normalized().dot(Eigen::Vector3d(0.6, 0.8, 0.0)), 1.0, 1e-12);
}

TEST(FaultInjectorTest, OcclusionLosesThePrismButNotTheControlPoints) {
  FaultInjector faults(planOf({fault(FaultType::kTotalStationOcclusion, 0.0, 1.0)}), 7);
  core::TotalStationObservation prism, control, later;
  prism.time = control.time = 0.5;
  prism.target = later.target = "prism";
  control.target = "CP1";
  later.time = 1.5;
  EXPECT_FALSE(faults.totalStation(prism, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(faults.totalStation(control, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(faults.totalStation(later, Eigen::Vector3d::Zero()));
  EXPECT_EQ(faults.affected()[0], 1);
}

TEST(FaultInjectorTest, DelayWithJitterStaysInOrderAndInItsBounds) {
  Fault f = fault(FaultType::kDelay, 1.0, 2.0);
  f.stream = core::MessageKind::kLidar2d;
  f.delay = 0.2;
  f.jitter = 0.3;
  FaultInjector faults(planOf({f}), 7);
  EXPECT_EQ(*faults.arrival(core::MessageKind::kLidar2d, 0.9), 0.9);
  EXPECT_EQ(*faults.arrival(core::MessageKind::kImu, 1.5), 1.5);  // another stream is not delayed
  double previous = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double sent = 1.0 + 0.01 * i;
    const double arrival = *faults.arrival(core::MessageKind::kLidar2d, sent);
    EXPECT_GE(arrival, previous);
    EXPECT_GE(arrival, sent + 0.2);
    EXPECT_LE(arrival, std::max(previous, sent + 0.5));
    previous = arrival;
  }
  // After the fault the backlog drains: nothing overtakes the last delayed message.
  EXPECT_EQ(*faults.arrival(core::MessageKind::kLidar2d, 2.0), std::max(previous, 2.0));
  EXPECT_EQ(faults.affected()[0], 100);
}

TEST(FaultInjectorTest, DropLosesMessagesOfItsStreamOnly) {
  Fault f = fault(FaultType::kDrop, 0.0, 1.0);
  f.stream = core::MessageKind::kOdometry;
  f.probability = 1.0;
  FaultInjector faults(planOf({f}), 7);
  EXPECT_FALSE(faults.arrival(core::MessageKind::kOdometry, 0.5).has_value());
  EXPECT_TRUE(faults.arrival(core::MessageKind::kOdometry, 1.0).has_value());
  EXPECT_TRUE(faults.arrival(core::MessageKind::kImu, 0.5).has_value());
}

TEST(FaultInjectorTest, WithoutFaultsNothingChanges) {
  FaultInjector faults(FaultPlan{}, 7);
  core::ImuSample s = imuAt(1.0);
  faults.imu(s);
  EXPECT_EQ(s.gyro, imuAt(1.0).gyro);
  core::WheelEncoderSample e = encodersAt(1.0, 12345);
  faults.encoders(e);
  EXPECT_EQ(e.ticks, encodersAt(1.0, 12345).ticks);
  EXPECT_EQ(*faults.arrival(core::MessageKind::kLidar2d, 3.25), 3.25);
}

}  // namespace
}  // namespace slamsim::harness
