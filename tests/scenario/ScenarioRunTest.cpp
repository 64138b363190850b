// End-to-end runs of the harness through the scenario library.
#include <gtest/gtest.h>

#include "TestPaths.h"
#include "scenario/ScenarioConfig.h"
#include "scenario/ScenarioRunner.h"

namespace slamsim::scenario {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

TEST(ScenarioRunTest, ClosedLoopInTheLivingRoomEndsWithinFiveCentimetres) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/living_room_loop.yaml", {}, kResources);
  const RunResult r = runScenario(c);
  EXPECT_TRUE(r.route_completed);
  const core::StampedPose3& first = r.ground_truth.front();
  const core::StampedPose3& last = r.ground_truth.back();
  EXPECT_LE((last.position - first.position).head<2>().norm(), 0.05);
  EXPECT_TRUE(r.allExpectationsPassed());
  // Fixed-rate ground truth: 50 Hz over the whole duration, first sample at t = 0.
  EXPECT_EQ(r.ground_truth.size(), static_cast<size_t>(c.duration * 50.0) + 1);
  EXPECT_DOUBLE_EQ(first.time, 0.0);
}

TEST(ScenarioRunTest, StrafingCorridorRunWithFixedHeading) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/office_corridor.yaml", {}, kResources);
  const RunResult r = runScenario(c);
  EXPECT_TRUE(r.route_completed);
  EXPECT_LE(r.route_end_error, 0.05);
}

// lidar_odom in lockstep with the simulation: two laps of the living room with default noise.
TEST(ScenarioRunTest, LidarOdometryMapsTheLivingRoom) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml", {}, kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory_errors.has_value());
  ASSERT_TRUE(r.map_agreement.has_value());
  EXPECT_LE(r.trajectory_errors->ate_rmse, 0.05);
  EXPECT_GE(r.map_agreement->iou, 0.8);
  EXPECT_EQ(r.estimate.size(), static_cast<size_t>(r.sensor_counts.at("lidar2d_scans")));
  EXPECT_TRUE(r.allExpectationsPassed());
}

// ekf_lei (laser + encoders + gyro) with default noise on the same run: the bar.
TEST(ScenarioRunTest, EkfLeiMapsTheLivingRoom) {
  const ScenarioConfig c = loadScenario(
      test::sourceDir() + "/scenarios/living_room_slam.yaml",
      {"slam.pipeline=ekf_lei",
       "sensors.imu={rate: 200, noise: {gyro_noise_density: 1.7e-4, gyro_random_walk: 2.0e-5, "
       "accel_noise_density: 2.0e-3, accel_random_walk: 3.0e-3}}"},
      kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory_errors.has_value());
  EXPECT_LE(r.trajectory_errors->ate_rmse, 0.05);
  EXPECT_GE(r.map_agreement->iou, 0.8);
}

TEST(ScenarioRunTest, ExpectationFailureIsReported) {
  const ScenarioConfig c = loadScenario(test::sourceDir() + "/scenarios/living_room_loop.yaml",
                                        {"duration=5"}, kResources);
  const RunResult r = runScenario(c);
  EXPECT_FALSE(r.route_completed);
  EXPECT_FALSE(r.allExpectationsPassed());
}

}  // namespace
}  // namespace slamsim::scenario
