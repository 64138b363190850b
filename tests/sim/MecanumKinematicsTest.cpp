// Open-loop twist commands move the physical robot (contact-driven rollers) as Mecanum
// kinematics predicts. Each command first runs 0.5 s so the wheel speed loops settle, then the
// motion over the next 2 m (or one full turn) is compared with the kinematic prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestPaths.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/Scene.h"

namespace slamsim::sim {
namespace {

struct Motion {
  core::Pose2 start;
  core::Pose2 end;
  double seconds = 0.0;
};

Motion drive(const core::Twist2& twist, double seconds, double dt = 0.002) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  PhysicsSettings physics;
  physics.dt = dt;
  Scene scene = Scene::create(test::flatWorldXml(), robot, {0.0, 0.0, 0.0}, physics);
  MecanumDrive drive(scene);
  LockstepScheduler clock(dt);
  clock.addController("twist", 100.0, [&](double) { drive.command(twist); });
  clock.run(clock.stepsFor(0.5), [&] { scene.step(); });
  Motion motion;
  motion.start = scene.basePose2();
  clock.run(clock.stepsFor(seconds), [&] { scene.step(); });
  motion.end = scene.basePose2();
  motion.seconds = seconds;
  return motion;
}

// Checks a translation: position error <= 5 % of the distance, heading drift <= 3 degrees.
void expectTranslation(const core::Twist2& twist, double max_cross_track) {
  const double speed = std::hypot(twist.vx, twist.vy);
  const double seconds = 2.0 / speed;
  const Motion m = drive(twist, seconds);
  const core::Pose2 moved = m.start.between(m.end);  // in the start body frame
  const double expected_x = twist.vx * seconds;
  const double expected_y = twist.vy * seconds;
  const double error = std::hypot(moved.x - expected_x, moved.y - expected_y);
  EXPECT_LE(error, 0.05 * 2.0) << "moved (" << moved.x << ", " << moved.y << ") expected ("
                               << expected_x << ", " << expected_y << ")";
  EXPECT_LE(std::abs(moved.yaw), 3.0 * M_PI / 180.0) << "heading drift " << moved.yaw;
  // Cross-track: offset perpendicular to the commanded direction.
  const double cross = (-moved.x * expected_y + moved.y * expected_x) / 2.0;
  std::printf(
      "twist (%.2f, %.2f): moved (%.4f, %.4f) of (%.4f, %.4f): error %.2f %% of 2 m, "
      "heading drift %.3f deg, cross-track %.4f m\n",
      twist.vx, twist.vy, moved.x, moved.y, expected_x, expected_y, 100.0 * error / 2.0,
      moved.yaw * 180.0 / M_PI, cross);
  EXPECT_LE(std::abs(cross), max_cross_track) << "cross-track " << cross;
}

TEST(MecanumKinematicsTest, PureForward) { expectTranslation({0.3, 0.0, 0.0}, 0.05); }

TEST(MecanumKinematicsTest, PureLateralStrafe) { expectTranslation({0.0, 0.3, 0.0}, 0.02); }

TEST(MecanumKinematicsTest, Diagonal) { expectTranslation({0.2, 0.2, 0.0}, 0.05); }

TEST(MecanumKinematicsTest, InPlaceRotation) {
  // One full turn at 0.5 rad/s: each wheel travels about 2 m along its rolling direction.
  const double rate = 0.5;
  const double seconds = 2.0 * M_PI / rate;
  const Motion m = drive({0.0, 0.0, rate}, seconds);
  const core::Pose2 moved = m.start.between(m.end);
  // A full turn brings the heading back; the unwrapped angle is checked through the mean
  // rate, which would be off by 2 pi / seconds if the robot turned a lap more or less.
  EXPECT_LE(std::abs(moved.yaw), 0.05 * 2.0 * M_PI) << "yaw after one turn " << moved.yaw;
  EXPECT_LE(std::hypot(moved.x, moved.y), 0.02) << "centre drifted while turning";
}

TEST(MecanumKinematicsTest, RotationRateMatchesKinematics) {
  const double rate = 0.5;
  const Motion m = drive({0.0, 0.0, rate}, 2.0);
  const double turned = core::normalizeAngle(m.end.yaw - m.start.yaw);
  std::printf("rotation: turned %.4f rad of %.4f (%.2f %% error)\n", turned, rate * 2.0,
              100.0 * (turned - rate * 2.0) / (rate * 2.0));
  EXPECT_NEAR(turned, rate * 2.0, 0.05 * rate * 2.0);
}

}  // namespace
}  // namespace slamsim::sim
