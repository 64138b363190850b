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

// Odometry of a robot driving forward and turning: reading i at 0.1 i s, 0.1 i m along x,
// heading 0.05 i rad, with its velocity.
core::OdometryReading odometryAt(int i) {
  core::OdometryReading r;
  r.time = 0.1 * i;
  r.pose = {0.1 * i, 0.0, 0.05 * i};
  r.velocity = core::Twist2{1.0, 0.0, 0.5 + 0.01 * i};
  return r;
}

void expectSameReading(const core::OdometryReading& a, const core::OdometryReading& b,
                       const std::string& what) {
  // To the last few bits: a compiler may contract 0.5 + 0.01 i differently in two places.
  EXPECT_DOUBLE_EQ(a.pose.x, b.pose.x) << what;
  EXPECT_DOUBLE_EQ(a.pose.y, b.pose.y) << what;
  EXPECT_DOUBLE_EQ(a.pose.yaw, b.pose.yaw) << what;
  ASSERT_EQ(a.velocity.has_value(), b.velocity.has_value()) << what;
  if (a.velocity) {
    EXPECT_DOUBLE_EQ(a.velocity->wz, b.velocity->wz) << what;
  }
}

// Readings 0..n-1 through the injector.
std::vector<core::OdometryReading> odometryThrough(FaultInjector& faults, int n) {
  std::vector<core::OdometryReading> out;
  for (int i = 0; i < n; ++i) {
    core::OdometryReading r = odometryAt(i);
    faults.odometry(r);
    out.push_back(r);
  }
  return out;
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

TEST(FaultInjectorTest, OdometryStallRepeatsTheLastReadingThenJumpsToTheTruth) {
  Fault f = fault(FaultType::kOdometryStall, 0.25, 0.35);  // only reading 3 may begin a stall
  f.probability = 1.0;
  f.messages = 4;
  FaultInjector faults(planOf({f}), 7);
  const std::vector<core::OdometryReading> out = odometryThrough(faults, 10);
  for (int i : {0, 1, 2, 7, 8, 9})
    expectSameReading(out[i], odometryAt(i), "truth " + std::to_string(i));
  for (int i = 3; i <= 6; ++i) {
    expectSameReading(out[i], odometryAt(2), "frozen " + std::to_string(i));
    EXPECT_EQ(out[i].time, odometryAt(i).time);  // stale values, fresh stamps
  }
  EXPECT_EQ(faults.affected()[0], 4);
  // The release carries the motion of readings 3 to 7 in one step: 0.5 m and 0.25 rad.
  EXPECT_NEAR(faults.largestJumps()[0].translation, 0.5, 1e-12);
  EXPECT_NEAR(faults.largestJumps()[0].rotation, 0.25, 1e-12);
}

TEST(FaultInjectorTest, OdometryStallsFollowEachOtherAndTheLastRunsPastTheEnd) {
  Fault f = fault(FaultType::kOdometryStall, 0.15, 0.55);  // readings 2 to 5 may begin a stall
  f.probability = 1.0;
  f.messages = 2;
  FaultInjector faults(planOf({f}), 7);
  const std::vector<core::OdometryReading> out = odometryThrough(faults, 10);
  // Stalls at 2-3 (release 4) and 5-6 (release 7): the release never begins a stall, and the
  // stall begun at 5 s freezes reading 6 beyond the interval.
  const std::vector<int> sent_as = {0, 1, 1, 1, 4, 4, 4, 7, 8, 9};
  for (int i = 0; i < 10; ++i) expectSameReading(out[i], odometryAt(sent_as[i]), std::to_string(i));
  EXPECT_EQ(faults.affected()[0], 4);
  EXPECT_NEAR(faults.largestJumps()[0].translation, 0.3, 1e-12);
}

TEST(FaultInjectorTest, OdometryStallNeedsAReadingToRepeat) {
  Fault f = fault(FaultType::kOdometryStall, 0.0, 0.05);
  f.probability = 1.0;
  f.messages = 3;
  FaultInjector faults(planOf({f}), 7);
  const std::vector<core::OdometryReading> out = odometryThrough(faults, 4);
  for (int i = 0; i < 4; ++i) expectSameReading(out[i], odometryAt(i), std::to_string(i));
  EXPECT_EQ(faults.affected()[0], 0);
}

TEST(FaultInjectorTest, OdometrySpikeOffsetsExactlyOneReading) {
  Fault f = fault(FaultType::kOdometrySpike, 0.25, 0.45);  // readings 3 and 4
  f.probability = 1.0;
  f.translation = 0.5;
  f.rotation = 1.5;
  FaultInjector faults(planOf({f}), 7);
  const std::vector<core::OdometryReading> out = odometryThrough(faults, 8);
  // Reading 4 follows the spike, so it is the truth: the spike is isolated.
  for (int i : {0, 1, 2, 4, 5, 6, 7}) expectSameReading(out[i], odometryAt(i), std::to_string(i));
  const core::Pose2 offset = odometryAt(3).pose.between(out[3].pose);
  EXPECT_NEAR(std::hypot(offset.x, offset.y), 0.5, 1e-12);
  EXPECT_NEAR(std::abs(offset.yaw), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(out[3].velocity->wz, odometryAt(3).velocity->wz);  // only the pose is off
  EXPECT_EQ(faults.affected()[0], 1);
  // Into the spike or back out of it, the largest step is at least the spike's rotation.
  EXPECT_GE(faults.largestJumps()[0].rotation, 1.5 - 0.05);
}

TEST(FaultInjectorTest, OdometrySpikesAreSeededAndNeverFollowEachOther) {
  Fault f = fault(FaultType::kOdometrySpike, 0.0, 100.0);
  f.probability = 1.0;
  f.translation = 0.2;
  f.rotation = 0.4;
  FaultInjector one(planOf({f}), 7), two(planOf({f}), 7);
  const std::vector<core::OdometryReading> a = odometryThrough(one, 40);
  const std::vector<core::OdometryReading> b = odometryThrough(two, 40);
  std::set<double> signs;
  for (int i = 0; i < 40; ++i) {
    expectSameReading(a[i], b[i], std::to_string(i));
    const core::Pose2 offset = odometryAt(i).pose.between(a[i].pose);
    if (i % 2 == 1) {
      expectSameReading(a[i], odometryAt(i), std::to_string(i));
    } else {
      EXPECT_NEAR(std::hypot(offset.x, offset.y), 0.2, 1e-12);
      signs.insert(offset.yaw > 0 ? 1.0 : -1.0);
    }
  }
  EXPECT_EQ(signs, (std::set<double>{-1.0, 1.0}));
  EXPECT_EQ(one.affected()[0], 20);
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
  core::OdometryReading o = odometryAt(3);
  faults.odometry(o);
  expectSameReading(o, odometryAt(3), "odometry");
}

}  // namespace
}  // namespace slamsim::harness
