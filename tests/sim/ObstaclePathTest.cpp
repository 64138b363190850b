// Where a moving obstacle is at known times on known paths: straight out and back, a square
// loop, an L walked back and forth, a late start and an offset, and a long run.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/ObstaclePath.h"

namespace slamsim::sim {
namespace {

MovingObstacle walker(std::vector<std::array<double, 2>> waypoints, PathMode mode, double speed) {
  MovingObstacle o;
  o.name = "walker";
  o.waypoints = std::move(waypoints);
  o.mode = mode;
  o.speed = speed;
  return o;
}

void expectPose(const core::Pose2& p, double x, double y, double yaw) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
  EXPECT_NEAR(std::remainder(p.yaw - yaw, 2.0 * M_PI), 0.0, 1e-12) << "yaw " << p.yaw;
}

TEST(ObstaclePathTest, BackAndForthWalksOutTurnsAndComesBack) {
  const ObstaclePath path(walker({{0.0, 0.0}, {4.0, 0.0}}, PathMode::kBackAndForth, 1.0));
  EXPECT_DOUBLE_EQ(path.cycleLength(), 8.0);
  expectPose(path.poseAt(0.0), 0.0, 0.0, 0.0);
  expectPose(path.poseAt(1.0), 1.0, 0.0, 0.0);
  expectPose(path.poseAt(5.0), 3.0, 0.0, M_PI);  // on the way back, facing back
  expectPose(path.poseAt(8.0), 0.0, 0.0, 0.0);   // one cycle: at the start, facing out
  expectPose(path.poseAt(9.5), 1.5, 0.0, 0.0);
}

TEST(ObstaclePathTest, ALoopClosesBackToItsFirstWaypoint) {
  const ObstaclePath path(
      walker({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}}, PathMode::kLoop, 0.5));
  EXPECT_DOUBLE_EQ(path.cycleLength(), 8.0);
  expectPose(path.poseAt(2.0), 1.0, 0.0, 0.0);
  expectPose(path.poseAt(6.0), 2.0, 1.0, M_PI / 2.0);
  expectPose(path.poseAt(10.0), 1.0, 2.0, M_PI);
  expectPose(path.poseAt(14.0), 0.0, 1.0, -M_PI / 2.0);  // the closing side, no waypoint of its own
  expectPose(path.poseAt(16.0), 0.0, 0.0, 0.0);
}

TEST(ObstaclePathTest, BackAndForthRetracesEveryCornerInReverse) {
  // 3 m east, 4 m north, then the same way back: a 14 m cycle.
  const ObstaclePath path(
      walker({{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}}, PathMode::kBackAndForth, 2.0));
  EXPECT_DOUBLE_EQ(path.cycleLength(), 14.0);
  expectPose(path.poseAt(2.5), 3.0, 2.0, M_PI / 2.0);   // s = 5
  expectPose(path.poseAt(5.0), 3.0, 1.0, -M_PI / 2.0);  // s = 10, coming back south
  expectPose(path.poseAt(6.0), 2.0, 0.0, M_PI);         // s = 12, heading west home
}

TEST(ObstaclePathTest, StandsAtItsOffsetUntilItsStartTime) {
  MovingObstacle o = walker({{0.0, 0.0}, {4.0, 0.0}}, PathMode::kBackAndForth, 0.5);
  o.start_time = 2.0;
  o.offset = 1.0;
  const ObstaclePath path(o);
  expectPose(path.poseAt(0.0), 1.0, 0.0, 0.0);
  expectPose(path.poseAt(2.0), 1.0, 0.0, 0.0);
  expectPose(path.poseAt(4.0), 2.0, 0.0, 0.0);
  // An offset beyond the turn starts it on the way back.
  o.offset = 6.0;
  expectPose(ObstaclePath(o).poseAt(0.0), 2.0, 0.0, M_PI);
}

TEST(ObstaclePathTest, APoseDependsOnTheTimeAloneEvenAfterALongRun) {
  const ObstaclePath path(walker({{0.0, 0.0}, {4.0, 0.0}}, PathMode::kBackAndForth, 1.25));
  // 100 000 s at 1.25 m/s is 15 625 whole cycles of 8 m, plus 1 s: 1.25 m out.
  expectPose(path.poseAt(100001.0), 1.25, 0.0, 0.0);
  EXPECT_EQ(path.poseAt(7.3).x, path.poseAt(7.3).x);
}

TEST(ObstaclePathTest, PathProblemsAreNamed) {
  EXPECT_EQ(pathProblem(walker({{0.0, 0.0}, {1.0, 0.0}}, PathMode::kLoop, 1.0)), "");
  EXPECT_NE(pathProblem(walker({{0.0, 0.0}}, PathMode::kLoop, 1.0)).find("at least two"),
            std::string::npos);
  EXPECT_NE(pathProblem(walker({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}}, PathMode::kBackAndForth, 1.0))
                .find("waypoints 1 and 2 are the same point"),
            std::string::npos);
  EXPECT_NE(
      pathProblem(walker({{0.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}}, PathMode::kLoop, 1.0)).find("loop"),
      std::string::npos);
  EXPECT_EQ(pathProblem(walker({{0.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}}, PathMode::kBackAndForth, 1.0)),
            "");
  EXPECT_TRUE(validObstacleName("walker_1-b"));
  EXPECT_FALSE(validObstacleName("a b"));
  EXPECT_FALSE(validObstacleName("x\"/>"));
  EXPECT_FALSE(validObstacleName(""));
}

}  // namespace
}  // namespace slamsim::sim
