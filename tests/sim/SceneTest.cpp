#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "sim/Scene.h"

namespace slamsim::sim {
namespace {

TEST(SceneTest, RobotStandsAtTheStartPoseInTheWorld) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  PhysicsSettings no_settling;
  no_settling.settle_time = 0.0;
  Scene scene = Scene::create(test::worldXml("living_room"), robot, {1.0, 1.5, 0.5}, no_settling);
  const core::Pose2 pose = scene.basePose2();
  EXPECT_NEAR(pose.x, 1.0, 1e-9);
  EXPECT_NEAR(pose.y, 1.5, 1e-9);
  EXPECT_NEAR(pose.yaw, 0.5, 1e-9);
  EXPECT_NEAR(scene.basePose(0.0).position.z(), robot.wheel_radius, 1e-9);
  EXPECT_DOUBLE_EQ(scene.model()->opt.timestep, 0.002);
}

TEST(SceneTest, SettlingLeavesTheRobotAtRestWhereItWasPut) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::worldXml("living_room"), robot, {1.0, 1.5, 0.5}, {});
  const core::Pose2 pose = scene.basePose2();
  EXPECT_NEAR(pose.x, 1.0, 1e-3);
  EXPECT_NEAR(pose.y, 1.5, 1e-3);
  EXPECT_NEAR(pose.yaw, 0.5, 1e-3);
  // On its rollers: the axle sinks below R by the gap between two sphere rollers at most.
  EXPECT_NEAR(scene.basePose(0.0).position.z(), robot.wheel_radius, 2e-3);
  double speed = 0.0;
  for (int i = 0; i < 6; ++i) speed = std::max(speed, std::abs(scene.data()->qvel[i]));
  EXPECT_LT(speed, 1e-3);
}

// Distance the base travels per metre the wheels' rims turn, driving straight from rest for 1 s
// at full speed: the wheels' grip.
double travelPerRimMetre(const PhysicsSettings& physics) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::worldXml("living_room"), robot, {1.0, 1.5, 0.0}, physics);
  mjData* d = scene.data();
  double hub0 = 0.0;
  for (int w = 0; w < 4; ++w) hub0 += d->qpos[scene.wheelQposAddress(w)] / 4.0;
  const double x0 = scene.basePose2().x;
  for (int i = 0; i < 500; ++i) {
    for (int w = 0; w < 4; ++w) d->ctrl[scene.wheelActuator(w)] = 20.0;
    scene.step();
  }
  double hub = 0.0;
  for (int w = 0; w < 4; ++w) hub += d->qpos[scene.wheelQposAddress(w)] / 4.0;
  return std::abs(scene.basePose2().x - x0) / std::abs((hub - hub0) * robot.wheel_radius);
}

TEST(SceneTest, FloorFrictionSetsEveryContactAndLowFrictionSlips) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  PhysicsSettings slippery;
  slippery.floor_friction = 0.02;
  const Scene scene =
      Scene::create(test::worldXml("living_room"), robot, {1.0, 1.5, 0.0}, slippery);
  for (int g = 0; g < scene.model()->ngeom; ++g) {
    EXPECT_DOUBLE_EQ(scene.model()->geom_friction[3 * g], 0.02);
  }
  const double grip = travelPerRimMetre({});
  const double slip = travelPerRimMetre(slippery);
  EXPECT_GT(grip, 0.9);  // the rollers' ~98 % of ideal forward speed, less the start
  EXPECT_LT(slip, 0.8 * grip);
}

TEST(SceneTest, EveryRobotGeomIsInTheRobotGroup) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::flatWorldXml(), robot, {}, {});
  const mjModel* m = scene.model();
  int robot_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const bool on_robot = m->geom_bodyid[g] != 0;
    if (on_robot) {
      ++robot_geoms;
      EXPECT_EQ(m->geom_group[g], kRobotGeomGroup) << mj_id2name(m, mjOBJ_GEOM, g);
    }
  }
  EXPECT_GT(robot_geoms, 30);
}

TEST(SceneTest, RobotDescriptionMatchesTheResearchPlatformSize) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::flatWorldXml(), robot, {}, {});
  double mass = 0.0;
  for (int b = 1; b < scene.model()->nbody; ++b) mass += scene.model()->body_mass[b];
  EXPECT_NEAR(mass, 5.0, 0.3);
  EXPECT_EQ(robot.ticks_per_rev, 1320);
  for (const char* mount : {"lidar", "imu", "camera", "prism"}) {
    EXPECT_GE(scene.mountSite(mount), 0) << mount;
  }
}

TEST(SceneTest, BadRobotFileIsAConfigError) {
  EXPECT_THROW(RobotDescription::load(test::sourceDir() + "/no/such/robot.yaml"),
               config::ConfigError);
}

TEST(SceneTest, BrokenWorldIsASimError) {
  EXPECT_THROW(MujocoModel::fromXmlString("<mujoco><worldbody><geom type=\"box\"/></mujoco>"),
               SimError);
}

}  // namespace
}  // namespace slamsim::sim
