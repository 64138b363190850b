// End-to-end runs of the harness through the scenario library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "TestPaths.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::harness {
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

// ekf_lei (laser + encoders + gyro and accelerometer) with default noise on the same run: the
// accuracy docs/RESULTS.md reports for it, with margin.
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

// RMSE of the estimate's x (the corridor axis) against ground truth at the nearest sample.
double alongAxisRmse(const RunResult& r) {
  double sum = 0.0;
  size_t j = 0;
  for (const core::StampedPose3& e : r.estimate) {
    while (j + 1 < r.ground_truth.size() && std::abs(r.ground_truth[j + 1].time - e.time) <=
                                                std::abs(r.ground_truth[j].time - e.time)) {
      ++j;
    }
    const double dx = e.position.x() - r.ground_truth[j].position.x();
    sum += dx * dx;
  }
  return std::sqrt(sum / r.estimate.size());
}

// Along a corridor whose scans look alike, ekf_lei (wheels and IMU carry the axis where the
// ICP covariance says the scan cannot) beats scan matching alone.
TEST(ScenarioRunTest, EkfLeiBeatsLidarOdometryAlongTheCorridorAxis) {
  const std::string path = test::sourceDir() + "/scenarios/office_corridor_slam.yaml";
  const RunResult fused = runScenario(loadScenario(path, {}, kResources));
  const RunResult matched =
      runScenario(loadScenario(path, {"slam.pipeline=lidar_odom"}, kResources));
  const double fused_axis = alongAxisRmse(fused), matched_axis = alongAxisRmse(matched);
  std::printf("along the corridor axis: ekf_lei %.4f m, lidar_odom %.4f m RMSE\n", fused_axis,
              matched_axis);
  EXPECT_LT(fused_axis, 0.7 * matched_axis);
  EXPECT_TRUE(fused.allExpectationsPassed());
}

// The graph back end on the same run: loop closures bring the ATE below every front end's
// (0.013-0.018 m), every accepted closure is true by the ground truth, and the map, drawn from
// the optimised poses, matches the floor plan.
TEST(ScenarioRunTest, GraphClosesTrueLoopsInTheLivingRoom) {
  const ScenarioConfig c = loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml",
                                        {"slam.pipeline=graph"}, kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory_errors.has_value());
  ASSERT_TRUE(r.online_errors.has_value());
  ASSERT_TRUE(r.loop_closures.has_value());
  std::printf("graph: ATE %.4f m (online %.4f), IoU %.3f, %zu closures, precision %.3f\n",
              r.trajectory_errors->ate_rmse, r.online_errors->ate_rmse, r.map_agreement->iou,
              r.loop_closures->accepted, r.loop_closures->precision);
  EXPECT_LE(r.trajectory_errors->ate_rmse, 0.010);
  EXPECT_GE(r.map_agreement->iou, 0.85);
  EXPECT_GE(r.loop_closures->accepted, 1u);
  EXPECT_DOUBLE_EQ(r.loop_closures->precision, 1.0);
  EXPECT_EQ(r.estimate.size(), r.estimate_online.size());
  ASSERT_EQ(r.slam_files.size(), 1u);
  EXPECT_EQ(r.slam_files[0].name, "graph.g2o");
}

// gmapping_improved (particle filter, selective resampling with KLD-sampling) on the same run:
// within 3 cm of the truth, and the best particle's map matches the floor plan. 3 cm cells:
// the room's walls lie on a 5 cm grid, which at 5 cm cells puts them on the borders between
// cells (docs/SLAM.md).
TEST(ScenarioRunTest, GmappingImprovedMapsTheLivingRoom) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml",
                   {"slam={pipeline: gmapping_improved, delta: 0.03}"}, kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory_errors.has_value());
  ASSERT_TRUE(r.map_agreement.has_value());
  std::printf("gmapping_improved: ATE %.4f m (online %.4f), IoU %.3f\n",
              r.trajectory_errors->ate_rmse, r.online_errors->ate_rmse, r.map_agreement->iou);
  EXPECT_LE(r.trajectory_errors->ate_rmse, 0.03);
  EXPECT_GE(r.map_agreement->iou, 0.8);
  EXPECT_EQ(r.estimate.size(), r.estimate_online.size());
  bool has_particle_log = false;
  for (const core::PipelineFile& f : r.slam_files) has_particle_log |= f.name == "particles.csv";
  EXPECT_TRUE(has_particle_log);
}

// lidar_odom_3d with the spinning lidar on the mast, along the first 40 s of the building
// parking lot's survey route (about 19 m of the lower deck): bounds with margin over what the
// first 60 s give in docs/SLAM.md's study (3D ATE 0.046 m, error rate 0.28 %), and every scan
// scored in 3D.
TEST(ScenarioRunTest, LidarOdometry3dFollowsTheParkingDeck) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/building_parking.yaml",
                   {"slam.pipeline=lidar_odom_3d", "duration=40", "expect.route_complete=false",
                    "sensors.total_station.enabled=false"},
                   kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory3d_errors.has_value());
  ASSERT_TRUE(r.map_cloud_distance.has_value());
  const std::int64_t scans = r.sensor_counts.at("lidar3d_scans");
  EXPECT_EQ(r.estimate.size(), static_cast<size_t>(scans));
  EXPECT_EQ(r.trajectory3d_errors->poses, static_cast<size_t>(scans));
  EXPECT_GT(r.trajectory3d_errors->distance, 15.0);
  EXPECT_LE(r.trajectory3d_errors->ate_rmse, 0.08);
  EXPECT_LE(r.trajectory3d_errors->error_rate, 0.01);
  EXPECT_LE(r.trajectory_errors->ate_rmse, 0.04);  // its planar part, scored like any pipeline's
  EXPECT_GT(r.map_cloud.size(), 100000u);
  EXPECT_LE(r.map_cloud_distance->mean, 0.08);
  EXPECT_FALSE(r.map.has_value());  // a 3D map only: no occupancy grid
}

// tsm along the same 40 s, the total station tracking the prism from the lower deck: each
// prism observation a factor, and the 3D error well under lidar_odom_3d's bounds above (the
// whole route gives 0.02 m, docs/RESULTS.md).
TEST(ScenarioRunTest, TsmHoldsTheParkingDeckToThePrism) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/building_parking.yaml",
                   {"slam.pipeline=tsm", "duration=40", "expect.route_complete=false"}, kResources);
  const RunResult r = runScenario(c);
  ASSERT_TRUE(r.trajectory3d_errors.has_value());
  const std::int64_t scans = r.sensor_counts.at("lidar3d_scans");
  EXPECT_EQ(r.estimate.size(), static_cast<size_t>(scans));
  std::map<std::string, double> counters;
  for (const core::PipelineCounter& k : r.slam_counters) counters[k.name] = k.value;
  EXPECT_GT(counters["prism_factors"], 300);
  EXPECT_GT(counters["keyframes"], 15);
  EXPECT_GT(counters["gravity_factors"], 0);
  EXPECT_GT(r.trajectory3d_errors->distance, 15.0);
  EXPECT_LE(r.trajectory3d_errors->ate_rmse, 0.03);
  EXPECT_LE(r.trajectory3d_errors->error_rate, 0.002);
}

TEST(ScenarioRunTest, ExpectationFailureIsReported) {
  const ScenarioConfig c = loadScenario(test::sourceDir() + "/scenarios/living_room_loop.yaml",
                                        {"duration=5"}, kResources);
  const RunResult r = runScenario(c);
  EXPECT_FALSE(r.route_completed);
  EXPECT_FALSE(r.allExpectationsPassed());
}

}  // namespace
}  // namespace slamsim::harness
