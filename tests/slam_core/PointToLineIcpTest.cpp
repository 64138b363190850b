#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "SyntheticRoom.h"
#include "slam_core/scan_matching/CorrelativeScanMatcher.h"
#include "slam_core/scan_matching/LidarOdometry.h"
#include "slam_core/scan_matching/PointToLineIcp.h"

namespace slamsim::core {
namespace {

LidarScan scanAt(const Pose2& pose, int beams = 360) { return test::roomScanAt(pose, beams); }

TEST(PointToLineIcpTest, PerturbedStartConvergesToTheTruePose) {
  LidarOdometry helper;
  const Pose2 map_pose{2.0, 2.0, 0.0};
  LocalMap2d map(1, 0.03);
  std::vector<Eigen::Vector2d> world;
  for (const Eigen::Vector2d& p : helper.scanPoints(scanAt(map_pose)))
    world.push_back(p + Eigen::Vector2d(2, 2));
  map.addKeyScan(world);
  const Pose2 truth{2.3, 1.8, 0.15};
  const std::vector<Eigen::Vector2d> points = helper.scanPoints(scanAt(truth));
  const IcpResult r = matchPointToLine(points, map, {2.1, 2.0, 0.05});
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.pose.x, truth.x, 2e-3);
  EXPECT_NEAR(r.pose.y, truth.y, 2e-3);
  EXPECT_NEAR(r.pose.yaw, truth.yaw, 2e-3);
}

TEST(CorrelativeScanMatcherTest, FindsThePoseFromAFarGuessOnItsGrid) {
  LidarOdometry helper;
  LocalMap2d map(1, 0.03);
  std::vector<Eigen::Vector2d> world;
  for (const Eigen::Vector2d& p : helper.scanPoints(scanAt({2.0, 2.0, 0.0}))) {
    world.push_back(p + Eigen::Vector2d(2, 2));
  }
  map.addKeyScan(world);
  CorrelativeScanMatcher matcher;
  matcher.setMap(map);
  const Pose2 truth{2.25, 1.8, 0.12};
  double score = 0.0;
  const Pose2 found = matcher.match(helper.scanPoints(scanAt(truth)), {2.0, 2.0, 0.0}, &score);
  // Within one search step of the truth, then ICP from there lands on it.
  EXPECT_NEAR(found.x, truth.x, 0.05);
  EXPECT_NEAR(found.y, truth.y, 0.05);
  EXPECT_NEAR(found.yaw, truth.yaw, 0.011);
  EXPECT_GT(score, 0.5);
  const IcpResult refined = matchPointToLine(helper.scanPoints(scanAt(truth)), map, found);
  EXPECT_NEAR(refined.pose.x, truth.x, 2e-3);
  EXPECT_NEAR(refined.pose.yaw, truth.yaw, 2e-3);
}

TEST(PointToLineIcpTest, EmptyMapOrTooFewPointsIsNotTrusted) {
  LocalMap2d map;
  const IcpResult r = matchPointToLine({{1.0, 0.0}}, map, {0, 0, 0});
  EXPECT_FALSE(r.ok);
}

TEST(LidarOdometryTest, TracksAPathThroughTheRoomWithoutOdometry) {
  LidarOdometry lo;
  Pose2 truth{1.0, 1.0, 0.0};
  Pose2 last;
  for (int i = 0; i < 80; ++i) {
    truth = truth.compose({0.04, 0.0, 0.01});  // a gentle arc, 3.2 m
    last = lo.process(scanAt(truth), std::nullopt, {});
  }
  // The map frame is the first scan's pose.
  const Pose2 first{1.04, 1.0, 0.01};
  const Pose2 expected = first.between(truth);
  EXPECT_NEAR(last.x, expected.x, 0.02);
  EXPECT_NEAR(last.y, expected.y, 0.02);
  EXPECT_NEAR(last.yaw, expected.yaw, 0.01);
  EXPECT_EQ(lo.failedMatches(), 0);
}

}  // namespace
}  // namespace slamsim::core
