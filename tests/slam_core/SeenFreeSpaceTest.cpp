#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/scan_matching/SeenFreeSpace.h"

namespace slamsim::core {
namespace {

// A full circle of 360 beams, every one ending at `range` (or without a return).
LidarScan ringScan(double range, double range_max = 20.0) {
  LidarScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_max = range_max;
  scan.ranges.assign(360, range);
  return scan;
}

Eigen::Vector2d at(double range, double bearing) {
  return {range * std::cos(bearing), range * std::sin(bearing)};
}

TEST(SeenFreeSpaceTest, APointShortOfWhereTheBeamsEndedWasSeenThrough) {
  const LidarScan scan = ringScan(5.0);
  const Pose2 origin;
  // Margin 0.3 m + 3 % of the range.
  EXPECT_TRUE(SeenFreeSpace::seenThrough(scan, origin, at(3.0, 0.7), 0.3, 0.03));
  EXPECT_TRUE(SeenFreeSpace::seenThrough(scan, origin, at(4.5, -2.0), 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, origin, at(4.6, -2.0), 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, origin, at(5.0, 1.0), 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, origin, at(6.0, 1.0), 0.3, 0.03));
}

TEST(SeenFreeSpaceTest, TheScansPoseIsWhereItsBeamsStart) {
  const LidarScan scan = ringScan(5.0);
  const Pose2 laser{10.0, -4.0, 1.2};
  const Pose2 point = laser.compose({3.0, 1.0, 0.0});
  EXPECT_TRUE(SeenFreeSpace::seenThrough(scan, laser, {point.x, point.y}, 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, {}, {point.x, point.y}, 0.3, 0.03));
}

TEST(SeenFreeSpaceTest, BeamsWithoutAReturnSayNothing) {
  EXPECT_FALSE(SeenFreeSpace::seenThrough(ringScan(20.0), {}, at(3.0, 0.2), 0.3, 0.03));
  EXPECT_FALSE(
      SeenFreeSpace::seenThrough(ringScan(LidarScan::kNoReturn), {}, at(3.0, 0.2), 0.3, 0.03));
}

TEST(SeenFreeSpaceTest, AnObjectsEdgeStays) {
  LidarScan scan = ringScan(5.0);
  scan.ranges[180] = 2.0;  // beam 180 points along +x and hits something at 2 m
  // A point on the next beam's bearing at 2.5 m: that beam passed it, the one beside hit short.
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, {}, at(2.5, scan.angle_increment), 0.3, 0.03));
  EXPECT_TRUE(SeenFreeSpace::seenThrough(scan, {}, at(2.5, 3 * scan.angle_increment), 0.3, 0.03));
}

TEST(SeenFreeSpaceTest, APartialScanSeesNothingBehindIt) {
  LidarScan scan = ringScan(5.0);
  scan.angle_min = -M_PI / 2;
  scan.ranges.assign(181, 5.0);
  scan.angle_increment = M_PI / 180;
  EXPECT_TRUE(SeenFreeSpace::seenThrough(scan, {}, at(3.0, 0.0), 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, {}, at(3.0, M_PI), 0.3, 0.03));
  EXPECT_FALSE(SeenFreeSpace::seenThrough(scan, {}, at(3.0, 0.75 * M_PI), 0.3, 0.03));
}

TEST(SeenFreeSpaceTest, RemembersTheLastFewScansOnly) {
  SeenFreeSpace memory(1, 0.3, 0.03);
  EXPECT_TRUE(memory.empty());
  memory.add(ringScan(5.0), {});
  EXPECT_TRUE(memory.seenThrough(at(3.0, 0.0)));
  memory.add(ringScan(5.0), {100.0, 0.0, 0.0});  // the first one is forgotten
  EXPECT_FALSE(memory.seenThrough(at(3.0, 0.0)));
  EXPECT_TRUE(memory.seenThrough({103.0, 0.0}));
}

}  // namespace
}  // namespace slamsim::core
