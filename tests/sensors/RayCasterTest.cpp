// Rays against geometry whose distances are known exactly: a box face at x = 3, a post face at
// y = 2, a far box face at x = -100 and the floor plane, seen from (0, 0, 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "SensorTestSupport.h"
#include "sensors_sim/RayCaster.h"
#include "sim/MujocoModel.h"

namespace slamsim::sensors {
namespace {

// A sphere of the given geom group stands between the origin and the wall, 0.8 m away.
std::string fixtureXml(int sphere_group, int floor_group = 0) {
  return R"(<mujoco model="ray_fixture">
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1" group=")" +
         std::to_string(floor_group) + R"("/>
    <geom name="wall" type="box" pos="3.1 0 1" size="0.1 5 1"/>
    <geom name="post" type="box" pos="0 2.05 0.5" size="0.05 0.05 0.5"/>
    <geom name="far_wall" type="box" pos="-100.1 0 1" size="0.1 5 1"/>
    <body name="robot_part" pos="1 0 0.5">
      <geom name="shell" type="sphere" size="0.2" group=")" +
         std::to_string(sphere_group) + R"("/>
    </body>
  </worldbody>
</mujoco>)";
}

const Eigen::Vector3d kOrigin(0.0, 0.0, 0.5);
constexpr double kTolerance = 1e-6;

class RayCasterTest : public ::testing::Test {
 protected:
  sim::MujocoModel world_ = sim::MujocoModel::fromXmlString(fixtureXml(sim::kRobotGeomGroup));
  RayCaster rays_{world_.model(), world_.data()};
};

TEST_F(RayCasterTest, HitsEachSurfaceAtItsKnownDistance) {
  EXPECT_NEAR(rays_.cast(kOrigin, {0.0, 1.0, 0.0}), 2.0, kTolerance);     // post
  EXPECT_NEAR(rays_.cast(kOrigin, {0.0, 0.0, -1.0}), 0.5, kTolerance);    // floor
  EXPECT_NEAR(rays_.cast(kOrigin, {-1.0, 0.0, 0.0}), 100.0, kTolerance);  // far wall
  const double a = 30.0 * M_PI / 180.0;
  EXPECT_NEAR(rays_.cast(kOrigin, {std::cos(a), std::sin(a), 0.0}), 3.0 / std::cos(a), kTolerance);
  const Eigen::Vector3d down_forward = Eigen::Vector3d(1.0, 0.0, -1.0).normalized();
  EXPECT_NEAR(rays_.cast(kOrigin, down_forward), 0.5 * std::sqrt(2.0), kTolerance);
}

TEST_F(RayCasterTest, RayThatHitsNothingGivesANegativeDistance) {
  EXPECT_LT(rays_.cast(kOrigin, {0.0, -1.0, 0.0}), 0.0);
  EXPECT_LT(rays_.cast(kOrigin, {0.0, 0.0, 1.0}), 0.0);
  // Parallel to the floor just above it: no grazing hit.
  EXPECT_LT(rays_.cast({0.0, -1.0, 1e-3}, {0.0, -1.0, 0.0}), 0.0);
}

TEST_F(RayCasterTest, FarHitsAreNotClippedByTheCaster) {
  // Range limits belong to each sensor's model, not to the ray cast: 100 m comes back as is.
  EXPECT_NEAR(rays_.cast(kOrigin, {-1.0, 0.0, 0.0}), 100.0, kTolerance);
}

TEST_F(RayCasterTest, RobotGroupGeomsAreLeftOutAndOtherGroupsAreNot) {
  // With the sphere in the robot's group the ray goes through it to the wall ...
  EXPECT_NEAR(rays_.cast(kOrigin, {1.0, 0.0, 0.0}), 3.0, kTolerance);
  // ... and the same sphere in the default group stops it at its surface.
  sim::MujocoModel obstacle = sim::MujocoModel::fromXmlString(fixtureXml(0));
  RayCaster obstacle_rays(obstacle.model(), obstacle.data());
  EXPECT_NEAR(obstacle_rays.cast(kOrigin, {1.0, 0.0, 0.0}), 0.8, kTolerance);
}

TEST_F(RayCasterTest, FloorPlaneIsHitEvenInTheRobotGroup) {
  sim::MujocoModel world = sim::MujocoModel::fromXmlString(fixtureXml(0, sim::kRobotGeomGroup));
  RayCaster rays(world.model(), world.data());
  EXPECT_NEAR(rays.cast(kOrigin, {0.0, 0.0, -1.0}), 0.5, kTolerance);
}

TEST_F(RayCasterTest, CastAllMatchesSingleCastsWhateverTheThreadCount) {
  // Enough rays for the batch to be split over workers.
  const int n = 4096;
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < n; ++i) {
    const double azimuth = -M_PI + 2.0 * M_PI * i / n;
    const double elevation = -0.3 + 0.6 * (i % 17) / 16.0;
    directions.push_back({std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation)});
  }
  std::vector<double> single(3, 42.0);  // wrong size and stale values on purpose
  rays_.castAll(kOrigin, directions, single);
  ASSERT_EQ(single.size(), directions.size());
  const RayCaster threaded(world_.model(), world_.data(), 2);
  std::vector<double> parallel;
  threaded.castAll(kOrigin, directions, parallel);
  ASSERT_EQ(parallel.size(), directions.size());
  int hits = 0, misses = 0;
  for (int i = 0; i < n; ++i) {
    const double expected = rays_.cast(kOrigin, directions[i]);
    EXPECT_EQ(single[i], expected) << "ray " << i;
    EXPECT_EQ(parallel[i], expected) << "ray " << i;
    (expected >= 0.0 ? hits : misses)++;
  }
  // The fan sees both geometry and open sky, so slots of both kinds were checked.
  EXPECT_GT(hits, 0);
  EXPECT_GT(misses, 0);
}

TEST(RayCasterRobotTest, RaysPassThroughTheRobotsOwnGeomsToTheWall) {
  sim::Scene scene = test::makeScene("wall");
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  const double* base = d->xpos + 3 * scene.baseBody();
  // From 1 m behind the robot, through the middle of its chassis, towards the wall (x = 2.64).
  const Eigen::Vector3d origin(base[0] - 1.0, base[1], base[2] + 0.03);
  const Eigen::Vector3d forward(1.0, 0.0, 0.0);
  int first_geom = -1;
  const double unfiltered =
      mj_ray(m, d, origin.data(), forward.data(), nullptr, 1, -1, &first_geom);
  ASSERT_GE(first_geom, 0);
  ASSERT_EQ(m->geom_group[first_geom], sim::kRobotGeomGroup) << "the ray must cross the robot";
  ASSERT_LT(unfiltered, 1.0);

  const RayCaster rays(m, d);
  EXPECT_NEAR(rays.cast(origin, forward), 2.64 - origin.x(), kTolerance);
}

}  // namespace
}  // namespace slamsim::sensors
