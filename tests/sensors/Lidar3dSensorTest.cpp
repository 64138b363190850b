#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "SensorTestSupport.h"
#include "sensors_sim/Lidar3dSensor.h"

namespace slamsim::sensors {
namespace {

// Runs update() once per 2 ms step (the state is held) until a scan completes; gives up (a
// failure and an empty cloud) after two scan periods, so a broken sensor cannot hang the test.
core::PointCloud oneScan(Lidar3dSensor& lidar, double rate, double* end_time = nullptr) {
  for (int step = 1; step * 0.002 <= 2.0 / rate; ++step) {
    const double t = step * 0.002;
    if (auto cloud = lidar.update(t)) {
      if (end_time) *end_time = t;
      return *cloud;
    }
  }
  ADD_FAILURE() << "no scan completed within two scan periods";
  return {};
}

TEST(Lidar3dSensorTest, SpinningRingsSeeTheWallAtItsGeometricRange) {
  sim::Scene scene = test::makeScene("wall");
  Lidar3dConfig config;  // VLP-16-like
  Lidar3dSensor lidar(config, scene, 1);
  const core::PointCloud cloud = oneScan(lidar, config.rate);
  std::set<int> rings;
  int on_wall = 0;
  const double site_x = scene.data()->site_xpos[3 * scene.mountSite("lidar")];
  for (const auto& p : cloud.points) {
    rings.insert(p.ring);
    EXPECT_GE(p.time, 0.0f);
    EXPECT_LT(p.time, 0.1f);
    // Points on the wall face (x = 2.64 in the world) straight ahead.
    if (std::abs(p.y) < 0.5 && p.z > -0.15) {  // not the floor, 0.2 m below the sensor
      EXPECT_NEAR(p.x + site_x, 2.64, 2e-4);
      ++on_wall;
    }
  }
  EXPECT_EQ(rings.size(), 16u);
  EXPECT_GT(on_wall, 100);
}

TEST(Lidar3dSensorTest, RosetteStaysInItsFieldOfViewAndNeverRepeats) {
  sim::Scene scene = test::makeScene("wall");
  Lidar3dConfig config;
  config.pattern = Lidar3dConfig::Pattern::kRosette;
  Lidar3dSensor lidar(config, scene, 1);
  std::uint16_t ring = 0;
  double max_az = 0.0, max_el = 0.0;
  for (std::int64_t n = 0; n < config.points_per_scan; ++n) {
    const Eigen::Vector3d d = lidar.direction(n, &ring);
    max_az = std::max(max_az, std::abs(std::atan2(d.y(), d.x())));
    max_el = std::max(max_el, std::abs(std::asin(d.z())));
  }
  EXPECT_LE(max_az, 81.7 / 2 * M_PI / 180 + 1e-9);
  EXPECT_LE(max_el, 25.1 / 2 * M_PI / 180 + 1e-9);
  EXPECT_GT(max_az, 0.9 * 81.7 / 2 * M_PI / 180);
  // The second scan's directions are not the first scan's.
  const Eigen::Vector3d a = lidar.direction(100, &ring);
  const Eigen::Vector3d b = lidar.direction(100 + config.points_per_scan, &ring);
  EXPECT_GT((a - b).norm(), 1e-3);
  const core::PointCloud cloud = oneScan(lidar, config.rate);
  EXPECT_GT(cloud.points.size(), config.points_per_scan * 0.9);  // the wall fills the view
}

}  // namespace
}  // namespace slamsim::sensors
