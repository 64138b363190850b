#include <gtest/gtest.h>

#include <cmath>

#include "SensorTestSupport.h"
#include "sensors_sim/WheelEncoderSensor.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "slam_core/odometry/WheelOdometry.h"

namespace slamsim::sensors {
namespace {

TEST(WheelEncoderSensorTest, TicksEqualHubRotationTimesTicksPerRev) {
  sim::Scene scene = test::makeScene("wall", {-2.0, 0.0, 0.0});
  sim::MecanumDrive drive(scene);
  WheelEncoderSensor encoders({}, scene, 1);
  EXPECT_EQ(encoders.ticksPerRev(), 1320);
  std::array<double, 4> start_angle{};
  for (int w = 0; w < 4; ++w) start_angle[w] = scene.data()->qpos[scene.wheelQposAddress(w)];
  const core::WheelEncoderSample first = encoders.sample(0.0);
  sim::LockstepScheduler clock(scene.model()->opt.timestep);
  clock.addController("drive", 100.0, [&](double) { drive.command({0.2, 0.1, 0.3}); });
  clock.run(clock.stepsFor(3.0), [&] { scene.step(); });
  const core::WheelEncoderSample s = encoders.sample(3.0);
  for (int w = 0; w < 4; ++w) {
    const double turned = scene.data()->qpos[scene.wheelQposAddress(w)] - start_angle[w];
    const double expected = turned / (2.0 * M_PI) * 1320.0;
    EXPECT_LE(std::abs(static_cast<double>(s.ticks[w] - first.ticks[w]) - expected), 1.0)
        << "wheel " << w;
    EXPECT_GT(std::abs(expected), 100.0);
  }
}

TEST(WheelEncoderSensorTest, MissedTicksLoseTheConfiguredFraction) {
  sim::Scene scene = test::makeScene("wall", {-2.0, 0.0, 0.0});
  sim::MecanumDrive drive(scene);
  WheelEncoderConfig config;
  config.missed_tick = 0.05;
  WheelEncoderSensor lossy(config, scene, 3);
  WheelEncoderSensor exact({}, scene, 3);
  sim::LockstepScheduler clock(scene.model()->opt.timestep);
  clock.addController("drive", 100.0, [&](double) { drive.command({0.3, 0.0, 0.0}); });
  clock.addObserver("enc", 50.0, [&](double t) {
    lossy.sample(t);
    exact.sample(t);
  });
  clock.run(clock.stepsFor(5.0), [&] { scene.step(); });
  const auto a = lossy.sample(5.0), b = exact.sample(5.0);
  const double ratio = static_cast<double>(a.ticks[0]) / static_cast<double>(b.ticks[0]);
  EXPECT_NEAR(ratio, 0.95, 0.01);
}

TEST(WheelOdometryTest, StraightTicksIntegrateToTheKinematicDistance) {
  const core::MecanumKinematics kinematics(0.04, 0.10, 0.145);
  core::WheelOdometry odometry(kinematics);
  core::WheelEncoderSample s;
  s.ticks_per_rev = 1000;
  odometry.update(s);
  s.time = 1.0;
  s.ticks = {1000, 1000, 1000, 1000};  // one revolution each
  odometry.update(s);
  EXPECT_NEAR(odometry.pose().x, 2.0 * M_PI * 0.04, 1e-12);
  EXPECT_NEAR(odometry.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(odometry.velocity().vx, 2.0 * M_PI * 0.04, 1e-12);
}

}  // namespace
}  // namespace slamsim::sensors
