#include <gtest/gtest.h>

#include <cmath>

#include "sim/RouteFollower.h"

namespace slamsim::sim {
namespace {

// Integrates the follower's body twist on an ideal holonomic robot.
struct IdealRobot {
  core::Pose2 pose;
  double max_speed = 0.0;
  void apply(const core::Twist2& t, double dt) {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    pose.x += (c * t.vx - s * t.vy) * dt;
    pose.y += (s * t.vx + c * t.vy) * dt;
    pose.yaw = core::normalizeAngle(pose.yaw + t.wz * dt);
    max_speed = std::max(max_speed, std::hypot(t.vx, t.vy));
  }
};

RouteSpec square() {
  RouteSpec spec;
  spec.waypoints = {{2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}};
  spec.closed = true;
  return spec;
}

TEST(RouteFollowerTest, ClosedSquareEndsAtItsStart) {
  RouteFollower follower(square(), {0.0, 0.0, 0.0});
  EXPECT_NEAR(follower.length(), 8.0, 1e-12);
  IdealRobot robot;
  const double dt = 0.01;
  for (int i = 0; i < 10000 && !follower.finished(); ++i)
    robot.apply(follower.update(robot.pose, dt), dt);
  EXPECT_TRUE(follower.finished());
  EXPECT_LT(std::hypot(robot.pose.x, robot.pose.y), 0.011);
  EXPECT_LE(robot.max_speed, square().speed + 1e-9);
}

TEST(RouteFollowerTest, LapsRepeatTheCircuit) {
  RouteSpec spec = square();
  spec.laps = 3;
  RouteFollower follower(spec, {0.0, 0.0, 0.0});
  EXPECT_NEAR(follower.length(), 24.0, 1e-12);
}

TEST(RouteFollowerTest, CheckpointsStopTheRobotForTheirDwellOnEveryLap) {
  RouteSpec spec = square();
  spec.laps = 2;
  spec.checkpoints = {{0, 2.0}, {2, 3.5}};  // corners (2, 0) and (0, 2)
  RouteFollower follower(spec, {0.0, 0.0, 0.0});
  IdealRobot robot;
  const double dt = 0.01;
  // Time spent standing within 1 cm of each checkpoint, and how often it was reached.
  double at_a = 0.0, at_b = 0.0;
  int arrivals_a = 0, arrivals_b = 0;
  bool was_dwelling = false;
  int i = 0;
  for (; i < 40000 && !follower.finished(); ++i) {
    const core::Twist2 t = follower.update(robot.pose, dt);
    if (follower.dwelling()) {
      EXPECT_EQ(std::hypot(t.vx, t.vy), 0.0);
      const bool near_a = std::hypot(robot.pose.x - 2.0, robot.pose.y) < 0.011;
      const bool near_b = std::hypot(robot.pose.x, robot.pose.y - 2.0) < 0.011;
      EXPECT_TRUE(near_a || near_b) << robot.pose.x << " " << robot.pose.y;
      (near_a ? at_a : at_b) += dt;
      if (!was_dwelling) (near_a ? arrivals_a : arrivals_b)++;
    }
    was_dwelling = follower.dwelling();
    robot.apply(t, dt);
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_EQ(arrivals_a, 2);
  EXPECT_EQ(arrivals_b, 2);
  EXPECT_NEAR(at_a, 2 * 2.0, 2 * dt + 1e-9);
  EXPECT_NEAR(at_b, 2 * 3.5, 2 * dt + 1e-9);
  // Without checkpoints the same route is shorter in time by at least the dwells.
  RouteSpec two_laps = square();
  two_laps.laps = 2;
  RouteFollower unstopped(two_laps, {0.0, 0.0, 0.0});
  IdealRobot free_robot;
  int j = 0;
  for (; j < 40000 && !unstopped.finished(); ++j)
    free_robot.apply(unstopped.update(free_robot.pose, dt), dt);
  EXPECT_GT((i - j) * dt, 2 * (2.0 + 3.5));
}

TEST(RouteFollowerTest, FixedHeadingStrafesWithoutTurning) {
  RouteSpec spec;
  spec.waypoints = {{0.0, 1.5}};
  spec.closed = false;
  spec.heading = HeadingMode::kFixed;
  RouteFollower follower(spec, {0.0, 0.0, 0.3});
  IdealRobot robot;
  robot.pose = {0.0, 0.0, 0.3};
  for (int i = 0; i < 3000 && !follower.finished(); ++i)
    robot.apply(follower.update(robot.pose, 0.01), 0.01);
  EXPECT_TRUE(follower.finished());
  EXPECT_NEAR(robot.pose.yaw, 0.3, 1e-9);
  EXPECT_NEAR(robot.pose.y, 1.5, 0.011);
}

TEST(RouteFollowerTest, AccelerationIsLimited) {
  RouteSpec spec;
  spec.waypoints = {{10.0, 0.0}};
  spec.closed = false;
  spec.acceleration = 0.5;
  RouteFollower follower(spec, {0.0, 0.0, 0.0});
  const core::Twist2 first = follower.update({0.0, 0.0, 0.0}, 0.1);
  EXPECT_NEAR(first.vx, 0.05, 1e-12);
}

}  // namespace
}  // namespace slamsim::sim
