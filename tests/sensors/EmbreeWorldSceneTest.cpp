// The Embree ray caster against MuJoCo's mj_ray, the reference it must equal: every geom type,
// transparent and grouped geoms, moving bodies, and every beam of the 2D and 3D lidars' scans
// from free places in every world of worlds/. Distances are compared for exact equality (the
// Embree scene only selects candidates; MuJoCo's own per-geom tests give the distance).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "SensorTestSupport.h"
#include "SplitMix64.h"
#include "TestPaths.h"
#include "sensors_sim/EmbreeWorldScene.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RayCaster.h"
#include "sim/MujocoModel.h"
#include "sim/ObstaclePath.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::sensors {
namespace {

// A uniformly distributed unit direction.
Eigen::Vector3d randomDirection(slamsim::test::SplitMix64& rng) {
  const double z = 2.0 * rng.uniform() - 1.0, a = 2.0 * M_PI * rng.uniform();
  const double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

// `n` random directions, the same for a given seed.
std::vector<Eigen::Vector3d> randomDirections(std::uint64_t seed, size_t n) {
  slamsim::test::SplitMix64 rng{seed};
  std::vector<Eigen::Vector3d> directions(n);
  for (auto& d : directions) d = randomDirection(rng);
  return directions;
}

// Every primitive MuJoCo ray-casts, rotated off the axes, plus a mesh, a finite plane, a
// transparent box, a box in the robot's group and a box on a body with a free joint.
const char* kEveryGeomXml = R"(<mujoco model="every_geom">
  <asset>
    <mesh name="wedge" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/>
    <material name="invisible" rgba="1 1 1 0"/>
  </asset>
  <worldbody>
    <geom type="plane" size="0 0 0.1"/>
    <geom type="plane" size="1 2 0.1" pos="0 0 3" euler="180 0 0"/>
    <geom type="box" pos="3 0 1" size="0.1 2 1" euler="0 0 20"/>
    <geom type="sphere" pos="-2 1 0.8" size="0.4"/>
    <geom type="capsule" pos="0 -3 1" size="0.2 0.6" euler="30 40 0"/>
    <geom type="cylinder" pos="-3 -2 0.7" size="0.3 0.5" euler="70 10 30"/>
    <geom type="ellipsoid" pos="1.5 2.5 1" size="0.5 0.2 0.8" euler="10 50 80"/>
    <geom type="mesh" mesh="wedge" pos="-1 3 0.2" euler="0 0 45"/>
    <geom type="box" pos="0 1.5 1" size="0.3 0.3 0.3" rgba="1 0 0 0"/>
    <geom type="box" pos="1 -1.5 1" size="0.3 0.3 0.3" material="invisible"/>
    <geom type="box" pos="-1.5 -1 1" size="0.3 0.3 0.3" group="3"/>
    <body name="crate" pos="2 -2 1">
      <freejoint/>
      <geom type="box" size="0.25 0.25 0.25" euler="0 0 30"/>
    </body>
    <body name="fixed_shelf" pos="-2.5 2.5 1" euler="0 0 15">
      <geom type="box" size="0.5 0.1 0.6"/>
    </body>
  </worldbody>
</mujoco>)";

RayCaster reference(const sim::MujocoModel& world) {
  return RayCaster(world.model(), world.data(), 1, RayCasterBackend::kMujoco);
}

// Casts `directions` from `origin` with both backends; every distance must match exactly.
// Returns the number of hits.
int expectSameRanges(const RayCaster& embree, const RayCaster& mujoco,
                     const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& directions,
                     const std::string& where) {
  std::vector<double> fast, exact;
  embree.castAll(origin, directions, fast);
  mujoco.castAll(origin, directions, exact);
  int hits = 0, mismatches = 0;
  for (size_t i = 0; i < directions.size(); ++i) {
    hits += exact[i] >= 0.0;
    if (fast[i] == exact[i]) continue;
    if (++mismatches <= 5) {
      ADD_FAILURE() << where << " ray " << i << " (" << directions[i].transpose() << "): embree "
                    << fast[i] << ", mj_ray " << exact[i];
    }
  }
  EXPECT_EQ(mismatches, 0) << where;
  return hits;
}

TEST(EmbreeWorldSceneTest, EqualsMjRayOnEveryGeomTypeFromManyOrigins) {
  const sim::MujocoModel world = sim::MujocoModel::fromXmlString(kEveryGeomXml);
  const RayCaster embree(world.model(), world.data());
  const RayCaster mujoco = reference(world);
  const std::vector<Eigen::Vector3d> directions = randomDirections(7, 20000);
  slamsim::test::SplitMix64 rng{8};
  int hits = 0;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d origin(8.0 * rng.uniform() - 4.0, 8.0 * rng.uniform() - 4.0,
                                 0.1 + 2.5 * rng.uniform());
    hits += expectSameRanges(embree, mujoco, origin, directions, "origin " + std::to_string(k));
  }
  EXPECT_GT(hits, 12 * 10000);  // the floor takes half; the rest sees geoms and open sky
}

TEST(EmbreeWorldSceneTest, StaticBodiesGoInTheSceneAndPlanesAndMovingBodiesAreTestedPerRay) {
  const sim::MujocoModel world = sim::MujocoModel::fromXmlString(kEveryGeomXml);
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 1, 1};
  const EmbreeWorldScene scene(world.model(), world.data(), groups);
  // Box, sphere, capsule, cylinder, ellipsoid, mesh and the fixed shelf; the transparent boxes
  // and the robot-group box are out; two planes and the free crate are tested on every ray.
  EXPECT_EQ(scene.staticGeomCount(), 7u);
  EXPECT_EQ(scene.testedOnEveryRay(), 3u);
}

TEST(EmbreeWorldSceneTest, FollowsAMovingBodyWithoutRebuilding) {
  sim::MujocoModel world = sim::MujocoModel::fromXmlString(kEveryGeomXml);
  const RayCaster embree(world.model(), world.data());
  const RayCaster mujoco = reference(world);
  const Eigen::Vector3d origin(0.0, 0.0, 1.0);
  const Eigen::Vector3d towards_crate = Eigen::Vector3d(2.0, -2.0, 0.0).normalized();
  const double before = embree.cast(origin, towards_crate);
  // Move the crate 0.5 m away along the ray (its free joint's position).
  const int joint = world.model()->body_jntadr[mj_name2id(world.model(), mjOBJ_BODY, "crate")];
  double* qpos = world.data()->qpos + world.model()->jnt_qposadr[joint];
  qpos[0] += 0.5 * towards_crate.x();
  qpos[1] += 0.5 * towards_crate.y();
  mj_forward(world.model(), world.data());
  const double after = embree.cast(origin, towards_crate);
  EXPECT_EQ(after, mujoco.cast(origin, towards_crate));
  EXPECT_NEAR(after - before, 0.5, 0.2);  // the crate's rotated face is not square to the ray
}

TEST(EmbreeWorldSceneTest, RayOriginInsideAGeomHitsItsInsideLikeMjRay) {
  const sim::MujocoModel world = sim::MujocoModel::fromXmlString(kEveryGeomXml);
  const RayCaster embree(world.model(), world.data());
  const RayCaster mujoco = reference(world);
  const std::vector<Eigen::Vector3d> directions = randomDirections(3, 2000);
  // Inside the sphere and inside the rotated wall.
  expectSameRanges(embree, mujoco, {-2.0, 1.0, 0.8}, directions, "inside the sphere");
  expectSameRanges(embree, mujoco, {3.0, 0.0, 1.0}, directions, "inside the wall");
}

// Beam directions of the 2D lidar (1440 over the full circle) and of one scan of each 3D
// pattern, in the sensor frame (the sensors are level on flat floors).
std::vector<Eigen::Vector3d> lidarBeams() {
  std::vector<Eigen::Vector3d> beams;
  for (int i = 0; i < 1440; ++i) {
    const double a = -M_PI + 2.0 * M_PI * i / 1440.0;
    beams.push_back({std::cos(a), std::sin(a), 0.0});
  }
  sim::Scene scene = test::makeScene("flat");
  for (const auto pattern : {Lidar3dConfig::Pattern::kSpinning, Lidar3dConfig::Pattern::kRosette}) {
    Lidar3dConfig config;
    config.pattern = pattern;
    const Lidar3dSensor lidar(config, scene, 1);
    const std::int64_t n = pattern == Lidar3dConfig::Pattern::kSpinning
                               ? static_cast<std::int64_t>(config.rings) * 1800
                               : config.points_per_scan;
    std::uint16_t ring = 0;
    for (std::int64_t k = 0; k < n; ++k) beams.push_back(lidar.direction(k, &ring));
  }
  return beams;
}

std::vector<std::string> worldNames() {
  std::vector<std::string> names;
  for (const auto& entry :
       std::filesystem::directory_iterator(slamsim::test::sourceDir() + "/worlds")) {
    if (std::filesystem::exists(entry.path() / "world.xml")) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(EmbreeWorldSceneTest, EveryLidarBeamInEveryWorldEqualsMjRay) {
  const std::vector<Eigen::Vector3d> beams = lidarBeams();
  const std::vector<std::string> worlds = worldNames();
  ASSERT_GE(worlds.size(), 2u);
  for (const std::string& name : worlds) {
    const sim::MujocoModel world = sim::MujocoModel::fromFile(slamsim::test::worldXml(name));
    const core::OccupancyRaster plan =
        core::readMapServer(slamsim::test::sourceDir() + "/worlds/" + name + "/floorplan.yaml");
    const RayCaster embree(world.model(), world.data());
    const RayCaster mujoco = reference(world);
    slamsim::test::SplitMix64 rng{11};
    // mj_ray tests every geom: fewer origins in the large worlds keep the test quick.
    const int wanted = world.model()->ngeom > 300 ? 2 : 8;
    int origins = 0, hits = 0;
    while (origins < wanted) {
      const int col = static_cast<int>(rng.uniform() * plan.width());
      const int row = static_cast<int>(rng.uniform() * plan.height());
      if (plan.at(col, row) != core::OccupancyRaster::Cell::kFree) continue;
      // The 2D lidar's height and the mast's.
      for (const double z : {0.2, 0.6}) {
        const Eigen::Vector3d origin(plan.cellCenterX(col), plan.cellCenterY(row), z);
        hits += expectSameRanges(embree, mujoco, origin, beams, name);
      }
      ++origins;
    }
    EXPECT_GT(hits, 0) << name;
  }
}

// People and a cart walking through the living room: rays from around them, at times along
// their walk, give mj_ray's distances; most rays are spared the obstacles' geoms by their
// bodies' spheres, and that must never cost a hit.
TEST(EmbreeWorldSceneTest, EqualsMjRayWithObstaclesWalkingThroughTheWorld) {
  const sim::RobotDescription robot = sim::RobotDescription::load(slamsim::test::robotYaml());
  std::vector<sim::MovingObstacle> obstacles(3);
  obstacles[0].name = "across";
  obstacles[0].waypoints = {{2.0, 0.4}, {2.0, 2.2}};
  obstacles[1].name = "round";
  obstacles[1].mode = sim::PathMode::kLoop;
  obstacles[1].waypoints = {{5.0, 0.8}, {6.5, 0.8}, {6.5, 3.5}, {5.0, 3.5}};
  obstacles[1].speed = 1.4;
  obstacles[2].name = "trolley";
  obstacles[2].kind = sim::ObstacleKind::kCart;
  obstacles[2].waypoints = {{1.5, 4.0}, {3.5, 6.5}};
  obstacles[2].speed = 0.6;
  sim::Scene scene = sim::Scene::create(slamsim::test::worldXml("living_room"), robot,
                                        {0.95, 1.2, 0.0}, {}, obstacles);
  const RayCaster embree(scene.model(), scene.data());
  const RayCaster mujoco(scene.model(), scene.data(), 1, RayCasterBackend::kMujoco);
  const std::vector<Eigen::Vector3d> directions = randomDirections(11, 4000);
  int hits = 0;
  for (int k = 0; k < 8; ++k) {
    const double t = 1.7 * k;
    scene.placeObstacles(t);
    mj_kinematics(scene.model(), scene.data());
    for (const sim::MovingObstacle& o : obstacles) {
      const core::Pose2 at = sim::ObstaclePath(o).poseAt(t);
      const Eigen::Vector3d origin(at.x - 0.8, at.y + 0.3, 0.2 + 0.15 * k);
      hits += expectSameRanges(embree, mujoco, origin, directions,
                               o.name + " at t = " + std::to_string(t));
    }
  }
  EXPECT_GT(hits, 8 * 3 * 1500);
}

void expectSameClouds(const core::PointCloud& p, const core::PointCloud& q) {
  ASSERT_EQ(p.points.size(), q.points.size());
  for (size_t i = 0; i < p.points.size(); ++i) {
    EXPECT_EQ(p.points[i].x, q.points[i].x) << i;
    EXPECT_EQ(p.points[i].y, q.points[i].y) << i;
    EXPECT_EQ(p.points[i].z, q.points[i].z) << i;
  }
}

// Whole scans as the sensors cast them, in batches of a few hundred rays per physics step.
// Regression: from this start Embree's coherent ray streams lost the first firing's upward
// rings (level rays along +x, direction y components straddling zero).
TEST(EmbreeWorldSceneTest, LivingRoomScansFromTheScenarioStartAreIdentical) {
  const sim::RobotDescription robot = sim::RobotDescription::load(slamsim::test::robotYaml());
  sim::Scene scene =
      sim::Scene::create(slamsim::test::worldXml("living_room"), robot, {0.95, 1.2, 0.0}, {});
  const RayCaster embree(scene.model(), scene.data());
  const RayCaster mujoco(scene.model(), scene.data(), 1, RayCasterBackend::kMujoco);
  for (const auto pattern : {Lidar3dConfig::Pattern::kSpinning, Lidar3dConfig::Pattern::kRosette}) {
    Lidar3dConfig config;
    config.pattern = pattern;
    config.range_sigma = 0.02;
    Lidar3dSensor fast(config, scene, 3, embree), exact(config, scene, 3, mujoco);
    int scans = 0;
    for (int step = 1; step <= 60; ++step) {
      const auto p = fast.update(step * 0.002), q = exact.update(step * 0.002);
      ASSERT_EQ(p.has_value(), q.has_value());
      if (!p) continue;
      expectSameClouds(*p, *q);
      ++scans;
    }
    EXPECT_EQ(scans, 1);
  }
}

TEST(EmbreeWorldSceneTest, SensorsGiveTheSameScansWithEitherBackend) {
  sim::Scene scene = test::makeScene("wall");
  const RayCaster embree(scene.model(), scene.data());
  const RayCaster mujoco(scene.model(), scene.data(), 1, RayCasterBackend::kMujoco);
  Lidar2dConfig config2d;
  config2d.motion_distortion = false;
  Lidar2dSensor fast2d(config2d, scene, 4, embree), exact2d(config2d, scene, 4, mujoco);
  const auto a = fast2d.update(0.0), b = exact2d.update(0.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->ranges, b->ranges);

  Lidar3dConfig config3d;
  Lidar3dSensor fast3d(config3d, scene, 4, embree), exact3d(config3d, scene, 4, mujoco);
  for (int step = 1; step <= 60; ++step) {
    const auto p = fast3d.update(step * 0.002), q = exact3d.update(step * 0.002);
    ASSERT_EQ(p.has_value(), q.has_value());
    if (p) expectSameClouds(*p, *q);
  }
}

}  // namespace
}  // namespace slamsim::sensors
