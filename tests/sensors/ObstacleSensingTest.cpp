// What each sensor makes of a person walking past: the 2D lidar's beam hits the near leg where
// the path has it at that time, with Embree and with mj_ray alike, and misses once it has walked
// on; the 3D lidar and the RGB-D camera (rendered and ray-cast) see it; it hides the prism from
// the total station while it crosses the line of sight; the ground-truth cloud leaves it out.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "SensorTestSupport.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RgbdCamera.h"
#include "sensors_sim/SiteFrame.h"
#include "sensors_sim/TotalStationSensor.h"
#include "sensors_sim/WorldSurfaceSampler.h"

namespace slamsim::sensors {
namespace {

using test::makeScene;

// Leg capsules: radius 0.075 m, 0.11 m either side of the body's centre line.
constexpr double kLegRadius = 0.075;
constexpr double kLegOffset = 0.11;

// Walking +y along x = `x` at 1 m/s from y = -4: at (x, 0) at t = 4 s, its legs one behind the
// other along the x axis.
sim::MovingObstacle personCrossingAt(double x) {
  sim::MovingObstacle p;
  p.name = "walker";
  p.waypoints = {{x, -4.0}, {x, 4.0}};
  p.speed = 1.0;
  return p;
}

// The scene as the sensors see it at `time`: the obstacles placed, the kinematics updated.
void showAt(sim::Scene& scene, double time) {
  scene.placeObstacles(time);
  mj_forward(scene.model(), scene.data());
}

Lidar2dConfig wholeScanAtOnce() {
  Lidar2dConfig c;
  c.motion_distortion = false;
  return c;
}

TEST(ObstacleSensingTest, ALidarBeamHitsAPersonWhereItWalksAndMissesItOnceItHasPassed) {
  sim::Scene scene = makeScene("flat", {}, {personCrossingAt(3.0)});
  const RayCaster embree(scene.model(), scene.data());
  const RayCaster mujoco(scene.model(), scene.data(), 1, RayCasterBackend::kMujoco);
  const Lidar2dConfig config = wholeScanAtOnce();
  const Lidar2dSensor fast(config, scene, 1, embree), exact(config, scene, 1, mujoco);
  const int forward = config.beams / 2;  // angle 0
  const double lidar_x = scene.data()->site_xpos[3 * scene.mountSite("lidar")];

  showAt(scene, 4.0);
  const std::vector<double> crossing = fast.instantaneousRanges();
  EXPECT_EQ(crossing, exact.instantaneousRanges());
  // Facing +y, its left leg is the nearer one, at x = 3 - 0.11.
  EXPECT_NEAR(crossing[forward], 3.0 - kLegOffset - kLegRadius - lidar_x, 1e-4);

  showAt(scene, 6.0);  // at (3, 2): the beam ahead runs free over the empty floor
  const std::vector<double> passed = fast.instantaneousRanges();
  EXPECT_EQ(passed, exact.instantaneousRanges());
  EXPECT_TRUE(std::isinf(passed[forward]));
  // The beam towards (3, 2) finds it instead.
  const int towards =
      forward +
      static_cast<int>(std::lround(std::atan2(2.0, 3.0 - lidar_x) / (2.0 * M_PI / config.beams)));
  EXPECT_LT(passed[towards], 3.7);
}

// A motion-distorted scan in lockstep with the walk: every beam at its own step, the person a
// little further on at each, and still the same ranges from both casters.
TEST(ObstacleSensingTest, ScansInLockstepWithTheWalkAgreeBetweenCasters) {
  sim::Scene scene = makeScene("flat", {}, {personCrossingAt(2.0)});
  const RayCaster embree(scene.model(), scene.data());
  const RayCaster mujoco(scene.model(), scene.data(), 1, RayCasterBackend::kMujoco);
  Lidar2dSensor fast({}, scene, 2, embree), exact({}, scene, 2, mujoco);
  int scans = 0, hits = 0;
  for (int step = 1; step <= 4000; ++step) {  // 8 s of 2 ms steps
    showAt(scene, step * 0.002);
    const auto a = fast.update(step * 0.002), b = exact.update(step * 0.002);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a) continue;
    ++scans;
    EXPECT_EQ(a->ranges, b->ranges) << "scan " << scans;
    for (double r : a->ranges) hits += std::isfinite(r);
  }
  EXPECT_EQ(scans, 128);
  EXPECT_GT(hits, 128);  // a few beams of most scans meet a leg
}

TEST(ObstacleSensingTest, TheThreeDimensionalLidarSeesAPersonAboveTheFloor) {
  sim::Scene scene = makeScene("flat", {}, {personCrossingAt(3.0)});
  auto pointsNearThePath = [&](double time) {
    showAt(scene, time);
    Lidar3dSensor lidar({}, scene, 3);
    const SiteFrame site = SiteFrame::of(scene.data(), scene.mountSite("lidar3d"));
    for (int step = 1; step <= 60; ++step) {
      const auto cloud = lidar.update(step * 0.002);
      if (!cloud) continue;
      int n = 0;
      for (const auto& p : cloud->points) {
        const Eigen::Vector3d w = site.position + site.rotation * Eigen::Vector3d(p.x, p.y, p.z);
        n += w.z() > 0.05 && std::hypot(w.x() - 3.0, w.y()) < 0.4;
      }
      return n;
    }
    return -1;
  };
  EXPECT_GT(pointsNearThePath(4.0), 20);
  EXPECT_EQ(pointsNearThePath(8.0), 0);  // at the far end of its path
}

TEST(ObstacleSensingTest, TheCameraSeesAPersonBetweenItAndTheWall) {
  sim::Scene scene = makeScene("wall", {}, {personCrossingAt(2.0)});
  RgbdCamera rendered({}, scene, 1);
  RgbdConfig depth_only;
  depth_only.color = false;
  RgbdCamera cast(depth_only, scene, 1);
  const int cam = mj_name2id(scene.model(), mjOBJ_CAMERA, "rgbd");
  const double camera_x = scene.data()->cam_xpos[3 * cam];
  auto centreDepth = [](const RgbdCamera& camera, const core::RgbdFrame& frame) {
    const int w = frame.intrinsics.width;
    return camera.trueDepth()[(frame.intrinsics.height / 2) * w + w / 2];
  };
  showAt(scene, 4.0);
  const double leg = 2.0 - kLegOffset - kLegRadius - camera_x;
  EXPECT_NEAR(centreDepth(rendered, rendered.capture(4.0)), leg, 2e-3);
  EXPECT_NEAR(centreDepth(cast, cast.capture(4.0)), leg, 2e-4);
  showAt(scene, 7.0);  // at (2, 3), out of the picture's centre: the wall again
  EXPECT_NEAR(centreDepth(rendered, rendered.capture(7.0)), 2.64 - camera_x, 2e-3);
  EXPECT_NEAR(centreDepth(cast, cast.capture(7.0)), 2.64 - camera_x, 2e-4);
}

TEST(ObstacleSensingTest, APersonCrossingTheLineOfSightHidesThePrism) {
  // Find the line of sight first, then walk across it where it runs at leg height.
  const Survey survey = Survey::load(slamsim::test::testWorldDir("wall") + "/survey.yaml");
  Eigen::Vector3d prism;
  {
    sim::Scene empty = makeScene("wall");
    prism = TotalStationSensor({}, survey, empty, 1).prismPosition();
  }
  const Eigen::Vector3d station = survey.stations.front().position;
  const Eigen::Vector3d on_sight = station + 0.8 * (prism - station);
  ASSERT_LT(on_sight.z(), 0.8);
  const Eigen::Vector2d across =
      Eigen::Vector2d(station.y() - prism.y(), prism.x() - station.x()).normalized();
  sim::MovingObstacle p;
  p.name = "passer_by";
  p.waypoints = {{on_sight.x() - 2.0 * across.x(), on_sight.y() - 2.0 * across.y()},
                 {on_sight.x() + 2.0 * across.x(), on_sight.y() + 2.0 * across.y()}};
  sim::Scene scene = makeScene("wall", {}, {p});
  for (const RayCasterBackend backend : {RayCasterBackend::kEmbree, RayCasterBackend::kMujoco}) {
    TotalStationSensor ts({}, survey, scene, 1, RayCaster(scene.model(), scene.data(), 1, backend));
    core::TotalStationObservation o;
    showAt(scene, 2.0);  // on the line of sight
    EXPECT_FALSE(ts.measure(ts.prismPosition(), "prism", 2.0, false, o));
    showAt(scene, 4.0);  // 2 m beside it
    EXPECT_TRUE(ts.measure(ts.prismPosition(), "prism", 4.0, false, o));
  }
}

TEST(ObstacleSensingTest, TheGroundTruthCloudLeavesObstaclesOut) {
  SurfaceSampling sampling;
  sampling.spacing = 0.1;
  sampling.region = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -5, -0.1), Eigen::Vector3d(5, 5, 2));
  sim::Scene empty = makeScene("flat");
  sim::Scene crowded = makeScene("flat", {}, {personCrossingAt(3.0)});
  showAt(crowded, 4.0);
  const auto a = sampleWorldSurfaces(empty.model(), empty.data(), sampling);
  const auto b = sampleWorldSurfaces(crowded.model(), crowded.data(), sampling);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 1000u);  // the floor
}

}  // namespace
}  // namespace slamsim::sensors
