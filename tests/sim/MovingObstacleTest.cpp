// Moving obstacles in a composed scene: mocap bodies of primitive geoms that rays and cameras
// see (group 1) and nothing touches (contype and conaffinity 0), placed from the time alone; a
// robot driving through a person's and a cart's paths moves exactly as in an empty world.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "TestPaths.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/MovingObstacle.h"
#include "sim/Scene.h"

namespace slamsim::sim {
namespace {

// Across the robot's path at x = 1.5, and straight at it along its path.
std::vector<MovingObstacle> crossingAndOncoming() {
  MovingObstacle person;
  person.name = "crossing";
  person.waypoints = {{1.5, -2.0}, {1.5, 2.0}};
  person.speed = 1.0;
  MovingObstacle cart;
  cart.name = "oncoming";
  cart.kind = ObstacleKind::kCart;
  cart.waypoints = {{4.0, 0.0}, {-1.0, 0.0}};
  cart.speed = 0.5;
  return {person, cart};
}

bool onObstacle(const mjModel* m, int geom) { return m->body_mocapid[m->geom_bodyid[geom]] >= 0; }

TEST(MovingObstacleTest, ObstaclesAreMocapBodiesThatTouchNothingAndRaysSee) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::flatWorldXml(), robot, {}, {}, crossingAndOncoming());
  const mjModel* m = scene.model();
  EXPECT_EQ(m->nmocap, 2);
  EXPECT_EQ(scene.obstacleCount(), 2u);
  int obstacle_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!onObstacle(m, g)) continue;
    ++obstacle_geoms;
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    EXPECT_EQ(m->geom_group[g], kObstacleGeomGroup);
  }
  EXPECT_EQ(obstacle_geoms, 5);  // a person's legs, torso and head; a cart's box
  // Standing at their t = 0 poses after settling: the person at its first waypoint facing +y.
  const int person = mj_name2id(m, mjOBJ_BODY, "obstacle_crossing");
  EXPECT_NEAR(scene.data()->xpos[3 * person], 1.5, 1e-12);
  EXPECT_NEAR(scene.data()->xpos[3 * person + 1], -2.0, 1e-12);
  EXPECT_NEAR(scene.data()->xquat[4 * person + 3], std::sin(M_PI / 4.0), 1e-12);
  // Placed for t = 1.25 s, the kinematics put it 1.25 m on.
  scene.placeObstacles(1.25);
  mj_kinematics(scene.model(), scene.data());
  EXPECT_NEAR(scene.data()->xpos[3 * person + 1], -0.75, 1e-12);
  // The head tops out at 1.7 m, the torso is 0.5 m wide.
  const int head = mj_name2id(m, mjOBJ_GEOM, "obstacle_crossing_head");
  EXPECT_NEAR(scene.data()->geom_xpos[3 * head + 2] + m->geom_size[3 * head], 1.7, 1e-12);
  const int torso = mj_name2id(m, mjOBJ_GEOM, "obstacle_crossing_torso");
  EXPECT_NEAR(2.0 * m->geom_size[3 * torso + 1], 0.5, 1e-12);
}

struct Drive {
  std::vector<double> qpos;
  double closest_obstacle = 1e9;  // m, nearest approach of an obstacle's centre to the base
  int obstacle_contacts = 0;
};

// 6 s forward at 0.5 m/s from the origin, the obstacles walking their paths in lockstep.
Drive driveThrough(const std::vector<MovingObstacle>& obstacles) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  Scene scene = Scene::create(test::flatWorldXml(), robot, {}, {}, obstacles);
  MecanumDrive drive(scene);
  LockstepScheduler clock(0.002);
  clock.addController("twist", 100.0, [&](double) { drive.command({0.5, 0.0, 0.0}); });
  Drive out;
  const mjModel* m = scene.model();
  clock.run(clock.stepsFor(6.0), [&] {
    scene.placeObstacles(clock.timeOfStep(clock.stepCount() + 1));
    scene.step();
    const mjData* d = scene.data();
    for (int i = 0; i < d->ncon; ++i) {
      out.obstacle_contacts +=
          onObstacle(m, d->contact[i].geom1) || onObstacle(m, d->contact[i].geom2);
    }
    for (int b = 0; b < m->nbody; ++b) {
      if (m->body_mocapid[b] < 0) continue;
      const double dx = d->xpos[3 * b] - d->xpos[3 * scene.baseBody()];
      const double dy = d->xpos[3 * b + 1] - d->xpos[3 * scene.baseBody() + 1];
      out.closest_obstacle = std::min(out.closest_obstacle, std::hypot(dx, dy));
    }
  });
  out.qpos.assign(scene.data()->qpos, scene.data()->qpos + m->nq);
  return out;
}

TEST(MovingObstacleTest, ARobotDrivingThroughTheirPathsIsNotPushed) {
  const Drive empty = driveThrough({});
  const Drive crowded = driveThrough(crossingAndOncoming());
  EXPECT_LT(crowded.closest_obstacle, 0.05);  // both pass right through the robot
  EXPECT_EQ(crowded.obstacle_contacts, 0);
  ASSERT_EQ(empty.qpos.size(), crowded.qpos.size());
  EXPECT_GT(empty.qpos[0], 2.5);
  // Not just close: the robot's state is the empty world's, bit for bit.
  for (size_t i = 0; i < empty.qpos.size(); ++i) EXPECT_EQ(empty.qpos[i], crowded.qpos[i]) << i;
}

TEST(MovingObstacleTest, TheComposedMjcfNamesEveryObstacleAndLoadsWithoutOne) {
  EXPECT_EQ(movingObstaclesXml({}), "");
  const std::string xml = movingObstaclesXml(crossingAndOncoming());
  EXPECT_NE(xml.find("<body name=\"obstacle_crossing\" mocap=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("obstacle_oncoming_box"), std::string::npos);
  EXPECT_NE(xml.find("size=\"0.45 0.3 0.5\""), std::string::npos);
}

}  // namespace
}  // namespace slamsim::sim
