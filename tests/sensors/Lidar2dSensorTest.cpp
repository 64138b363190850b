#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SensorTestSupport.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"

namespace slamsim::sensors {
namespace {

using test::makeScene;

Lidar2dConfig forwardBeams(int beams) {
  Lidar2dConfig c;
  c.beams = beams;
  c.motion_distortion = false;
  return c;
}

int forwardBeam(const Lidar2dConfig& c) { return c.beams / 2; }  // angle 0 with [-pi, pi)

double lidarX(const sim::Scene& scene) {
  return scene.data()->site_xpos[3 * scene.mountSite("lidar")];
}

TEST(Lidar2dSensorTest, NoiseFreeRangeToAWallMatchesGeometry) {
  sim::Scene scene = makeScene("wall");
  const Lidar2dConfig config = forwardBeams(360);
  Lidar2dSensor lidar(config, scene, 1);
  const auto scan = lidar.update(0.0);
  ASSERT_TRUE(scan.has_value());
  // The beam leaves from the lidar site; the site's heading after settling is within 1e-4 rad.
  const double expected = 2.64 - lidarX(scene);
  EXPECT_NEAR(scan->ranges[forwardBeam(config)], expected, 1e-6);
  EXPECT_EQ(scan->ranges.size(), 360u);
  EXPECT_NEAR(scan->angle_increment, 2.0 * M_PI / 360.0, 1e-15);
}

TEST(Lidar2dSensorTest, NoReturnIsInfinityAndNeverGetsNoise) {
  sim::Scene scene = makeScene("wall");
  Lidar2dConfig config = forwardBeams(36);
  config.range_sigma = 0.5;
  config.outlier = 0.0;
  Lidar2dSensor lidar(config, scene, 1);
  const auto scan = lidar.update(0.0);
  ASSERT_TRUE(scan.has_value());
  // Backwards (beam 0 = -pi) there is nothing within 12 m.
  EXPECT_TRUE(std::isinf(scan->ranges[0]) && scan->ranges[0] > 0);
}

TEST(Lidar2dSensorTest, RangeSigmaMatchesConfigurationAtAKnownRange) {
  sim::Scene scene = makeScene("wall");
  Lidar2dConfig config = forwardBeams(4);  // beam 2 points at the wall
  config.range_sigma = 0.01;
  config.range_sigma_per_m = 0.002;
  Lidar2dSensor lidar(config, scene, 9);
  const double truth = 2.64 - lidarX(scene);
  std::vector<double> samples;
  for (int k = 0; k < 12000; ++k) {
    const auto scan = lidar.update(k / config.rate);
    ASSERT_TRUE(scan.has_value()) << "scan " << k;
    samples.push_back(scan->ranges[2]);
  }
  const double expected_sigma = 0.01 + 0.002 * truth;
  std::printf("lidar2d at %.4f m: sigma %.6f m (configured %.6f), mean error %.6f m, n = %zu\n",
              truth, test::stddev(samples), expected_sigma, test::mean(samples) - truth,
              samples.size());
  EXPECT_NEAR(test::stddev(samples), expected_sigma, 0.05 * expected_sigma);
  EXPECT_NEAR(test::mean(samples), truth, 0.001);
}

TEST(Lidar2dSensorTest, DropoutRateMatches) {
  sim::Scene scene = makeScene("wall");
  Lidar2dConfig config = forwardBeams(4);
  config.dropout = 0.1;
  Lidar2dSensor lidar(config, scene, 2);
  int lost = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto scan = lidar.update(k / config.rate);
    ASSERT_TRUE(scan.has_value()) << "scan " << k;
    lost += std::isinf(scan->ranges[2]);
  }
  EXPECT_NEAR(lost / double(n), 0.1, 0.1 * 0.05);
}

// Rotating at 1 rad/s, each beam of the distorted scan equals that beam of the instantaneous
// scan taken at the physics step its time falls in: nothing more, nothing less.
TEST(Lidar2dSensorTest, MotionDistortionFollowsBeamTiming) {
  sim::Scene scene = makeScene("wall");
  sim::MecanumDrive drive(scene);
  Lidar2dConfig config;
  config.beams = 360;
  Lidar2dSensor lidar(config, scene, 1);
  Lidar2dSensor reference(forwardBeams(360), scene, 1);
  sim::LockstepScheduler clock(scene.model()->opt.timestep);
  clock.addController("turn", 100.0, [&](double) { drive.command({0.0, 0.0, 1.0}); });
  // The lidar runs every step, as in the scenario runner. After a second of spin-up, the
  // next scan is captured while the instantaneous scans of every step are recorded.
  std::vector<std::vector<double>> instantaneous;  // per step, all beams
  std::vector<double> step_times;
  std::optional<core::LidarScan> distorted;
  bool capturing = false;
  clock.addObserver("lidar", 1.0 / scene.model()->opt.timestep, [&](double t) {
    if (t >= 1.0 && !capturing && lidar.scanStartsBy(t)) capturing = true;
    if (capturing && !distorted) {
      instantaneous.push_back(reference.instantaneousRanges());
      step_times.push_back(t);
    }
    std::optional<core::LidarScan> scan = lidar.update(t);
    if (scan && capturing && !distorted) distorted = scan;
  });
  for (int step = 0; !distorted && step < 2000; ++step) clock.run(1, [&] { scene.step(); });
  ASSERT_TRUE(distorted.has_value()) << "no distorted scan within 2000 steps";
  int compared = 0;
  for (int i = 0; i < config.beams; ++i) {
    const double beam_time = distorted->time + distorted->beam_time[i];
    size_t step = 0;
    while (step_times[step] < beam_time - 1e-9) ++step;
    const double expected = instantaneous[step][i];
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(distorted->ranges[i]));
    } else {
      EXPECT_DOUBLE_EQ(distorted->ranges[i], expected) << "beam " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  // And it is not the scan an instantaneous snapshot at the scan start would give.
  int differing = 0;
  for (int i = 0; i < config.beams; ++i) {
    differing += std::isfinite(distorted->ranges[i]) && distorted->ranges[i] != instantaneous[0][i];
  }
  EXPECT_GT(differing, 100);
}

TEST(Lidar2dSensorTest, SameSeedSameNoiseOtherSeedOther) {
  sim::Scene scene = makeScene("wall");
  Lidar2dConfig config = forwardBeams(90);
  config.range_sigma = 0.01;
  Lidar2dSensor a(config, scene, 5), b(config, scene, 5), c(config, scene, 6);
  const auto sa = a.update(0.0), sb = b.update(0.0), sc = c.update(0.0);
  ASSERT_TRUE(sa && sb && sc);
  EXPECT_EQ(sa->ranges, sb->ranges);
  EXPECT_NE(sa->ranges, sc->ranges);
}

}  // namespace
}  // namespace slamsim::sensors
