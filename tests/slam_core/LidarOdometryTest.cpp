#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "SyntheticRoom.h"
#include "slam_core/scan_matching/LidarOdometry.h"

namespace slamsim::core {
namespace {

constexpr double kScanPeriod = 0.1;

// A scan of the synthetic room from `pose`, stamped `time`.
LidarScan scanAt(const Pose2& pose, double time) {
  LidarScan scan = test::roomScanAt(pose);
  scan.time = time;
  return scan;
}

// A fast turn through the room: 0.4 m/s forward, 1.2 rad/s (about 70 degrees a second).
Pose2 turningPath(int scan) {
  const Pose2 start{2.5, 2.0, 0.0};
  const double t = scan * kScanPeriod;
  const double v = 0.4, w = 1.2;
  return start.compose({v / w * std::sin(w * t), v / w * (1.0 - std::cos(w * t)), w * t});
}

// The wheel odometry's frame is its own.
Pose2 odometryOf(const Pose2& truth) { return Pose2{-4.0, 7.0, 1.0}.compose(truth); }

void expectNear(const Pose2& actual, const Pose2& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(normalizeAngle(actual.yaw - expected.yaw), 0.0, tolerance);
}

TEST(LidarOdometryTest, StaleOdometryThatCatchesUpAndASpikeDoNotDerailAFastTurn) {
  LidarOdometry lo;
  lo.setInitialPose(turningPath(0));
  std::vector<Pose2> readings;
  for (int k = 0; k < 40; ++k) readings.push_back(odometryOf(turningPath(k)));
  // Frozen for five scans, then 0.3 m and 0.6 rad in one step; later a 25 degree spike.
  for (int k = 11; k <= 15; ++k) readings[k] = readings[10];
  readings[25] = readings[25].compose({0.0, 0.0, 0.44});
  for (int k = 0; k < 40; ++k) {
    const Pose2 estimate = lo.process(scanAt(turningPath(k), k * kScanPeriod), readings[k], {});
    expectNear(estimate, turningPath(k), 0.02);
  }
  EXPECT_EQ(lo.motionPrior().staleReadings(), 5u);
  EXPECT_EQ(lo.motionPrior().rejectedReadings(), 1u);
  EXPECT_EQ(lo.refusedMatches(), 0);
}

// Two scans 0.1 m apart with neither odometry nor stamps to predict from: the second match
// corrects its prior (the first pose) by 0.1 m, more than the 5 cm allowed. Returns the second
// pose, given the wide search's windows.
Pose2 strideBeyondTheAllowedCorrection(double recovery_window, double recovery_angular_window,
                                       int* refused, int* recovered) {
  LidarOdometrySettings settings;
  settings.max_correction = 0.05;
  settings.recovery_window = recovery_window;
  settings.recovery_angular_window = recovery_angular_window;
  LidarOdometry lo(settings);
  lo.setInitialPose({1.5, 2.0, 0.0});
  lo.process(test::roomScanAt({1.5, 2.0, 0.0}), std::nullopt, {});
  const Pose2 second = lo.process(test::roomScanAt({1.6, 2.0, 0.0}), std::nullopt, {});
  *refused = lo.refusedMatches();
  *recovered = lo.recoveredMatches();
  return second;
}

TEST(LidarOdometryTest, AMatchThatStraysFurtherThanAllowedFromItsPriorIsRefused) {
  int refused = 0, recovered = 0;
  const Pose2 second = strideBeyondTheAllowedCorrection(0.0, 0.0, &refused, &recovered);
  // The prior stands: the base is where it was at the first scan.
  expectNear(second, {1.5, 2.0, 0.0}, 1e-9);
  EXPECT_EQ(refused, 1);
  EXPECT_EQ(recovered, 0);
}

TEST(LidarOdometryTest, ARefusedMatchIsRecoveredByTheWideSearchAroundItsPrior) {
  int refused = 0, recovered = 0;
  const Pose2 second = strideBeyondTheAllowedCorrection(0.3, 0.1, &refused, &recovered);
  expectNear(second, {1.6, 2.0, 0.0}, 0.01);
  EXPECT_EQ(refused, 1);
  EXPECT_EQ(recovered, 1);
}

// Half of the beams return from 11 m, beyond the room's walls, where the map has nothing.
LidarScan halfUnmapped(const Pose2& pose) {
  LidarScan scan = test::roomScanAt(pose);
  for (size_t i = 0; i < scan.ranges.size() / 2; ++i) scan.ranges[i] = 11.0;
  return scan;
}

TEST(LidarOdometryTest, AScanOfWhichTooLittleFindsTheMapIsRefused) {
  for (const double min_fraction : {0.3, 0.6}) {
    LidarOdometrySettings settings;
    settings.min_matched_fraction = min_fraction;
    settings.recovery_window = 0.0;
    settings.recovery_angular_window = 0.0;
    LidarOdometry lo(settings);
    lo.setInitialPose({2.0, 2.0, 0.0});
    lo.process(test::roomScanAt({2.0, 2.0, 0.0}), std::nullopt, {});
    const Pose2 pose = lo.process(halfUnmapped({2.05, 2.0, 0.0}), std::nullopt, {});
    if (min_fraction < 0.5) {
      expectNear(pose, {2.05, 2.0, 0.0}, 0.01);
      EXPECT_EQ(lo.refusedMatches(), 0);
    } else {
      expectNear(pose, {2.0, 2.0, 0.0}, 1e-9);  // the prior stands
      EXPECT_EQ(lo.refusedMatches(), 1);
    }
  }
}

// The synthetic room with a person (a 0.2 m disc) walking from (4, 3) to (4, 0.6) at 1 m/s.
LidarScan roomWithWalker(const Pose2& sensor, double t) {
  const Eigen::Vector2d person(4.0, 3.0 - std::min(2.4, t));
  LidarScan scan = test::roomScanAt(sensor);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = sensor.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Eigen::Vector2d o = Eigen::Vector2d(sensor.x, sensor.y) - person;
    const double b = o.dot(d), c = o.squaredNorm() - 0.04, disc = b * b - c;
    if (disc < 0.0) continue;
    const double hit = -b - std::sqrt(disc);
    if (hit > 0.0 && hit < scan.ranges[i]) scan.ranges[i] = hit;
  }
  scan.time = t;
  return scan;
}

TEST(LidarOdometryTest, PointsOnAPersonWalkingByLeaveTheMatchAndTheMap) {
  for (const bool reject : {false, true}) {
    LidarOdometrySettings settings;
    settings.reject_moving = reject;
    settings.key_distance = 0.05;  // a key scan at every stride
    LidarOdometry lo(settings);
    const Pose2 start{1.5, 2.0, 0.0};
    lo.setInitialPose(start);
    Pose2 estimate;
    for (int k = 0; k < 25; ++k) {
      const Pose2 truth{1.5 + 0.06 * k, 2.0, 0.0};
      estimate = lo.process(roomWithWalker(truth, 0.1 * k), std::nullopt, {});
    }
    if (reject) {
      EXPECT_GT(lo.movingScanPoints(), 0u);
      EXPECT_GT(lo.removedMapPoints(), 0u);
    } else {
      EXPECT_EQ(lo.movingScanPoints(), 0u);
      EXPECT_EQ(lo.removedMapPoints(), 0u);
    }
    expectNear(estimate, {1.5 + 0.06 * 24, 2.0, 0.0}, 0.02);
  }
}

// Ray casting in a 2.5 m wide corridor along x with door recesses 1 m wide and 15 cm deep in
// both walls at x = 7.5 and 22.5 and a 2 m side opening in the south wall at x = 15 (a stub
// closed 3.6 m further), a stretch of large_loop's first corridor; beams beyond 12 m return
// nothing.
double castCorridor(double x, double y, double angle) {
  test::Ray ray(x, y, angle);
  for (double side : {-1.0, 1.0}) {
    const double wall = 1.25 * side, back = 1.4 * side;
    // Wall segments between the recesses (and, in the south wall, the opening).
    std::vector<std::pair<double, double>> gaps = {{7.0, 8.0}, {22.0, 23.0}};
    if (side < 0) gaps.push_back({14.0, 16.0});
    std::sort(gaps.begin(), gaps.end());
    double from = -10.0;
    for (const auto& [a, b] : gaps) {
      ray.segment(from, wall, a, wall);
      from = b;
    }
    ray.segment(from, wall, 40.0, wall);
    for (const auto& [a, b] : gaps) {
      const double depth = (b - a > 1.5) ? -4.85 : back;  // the opening's stub, or a recess
      ray.segment(a, wall, a, depth);
      ray.segment(b, wall, b, depth);
      ray.segment(a, depth, b, depth);
    }
  }
  return ray.nearest() <= 12.0 ? ray.nearest() : LidarScan::kNoReturn;
}

LidarScan corridorScanAt(const Pose2& pose, double time) {
  LidarScan scan;
  scan.time = time;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_max = 12.0;
  for (int i = 0; i < 360; ++i) {
    scan.ranges.push_back(
        castCorridor(pose.x, pose.y, pose.yaw + scan.angle_min + i * scan.angle_increment));
  }
  return scan;
}

// The start of a run in a corridor: the map is the first scan alone, whose far wall points lie
// too far apart for a normal. Paired point to point they would follow the beams, which move
// with the robot, and hold the estimate where the robot started while it drives off
// (large_loop lost 1.2 m so in its first 2 s); the few recess and opening edges in view must
// carry the match along the axis.
TEST(LidarOdometryTest, KeepsUpWithARobotDrivingOffAlongACorridor) {
  LidarOdometry lo;
  const Pose2 start{10.0, 0.0, 0.0};
  lo.setInitialPose(start);
  constexpr double kPeriod = 1.0 / 16.0;
  // From rest to 1 m/s in 1 s, then 1 m/s: 2.5 m in 3 s.
  auto along = [](double t) { return t < 1.0 ? 0.5 * t * t : 0.5 + (t - 1.0); };
  for (int k = 0; k <= 48; ++k) {
    const double t = k * kPeriod;
    const Pose2 truth = start.compose({along(t), 0.0, 0.0});
    const Pose2 estimate = lo.process(corridorScanAt(truth, t), odometryOf(truth), {});
    SCOPED_TRACE("t = " + std::to_string(t));
    ASSERT_NEAR(estimate.x, truth.x, 0.05);
    ASSERT_NEAR(estimate.y, truth.y, 0.02);
  }
}

}  // namespace
}  // namespace slamsim::core
