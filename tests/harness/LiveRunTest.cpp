// A run advanced step by step: the same outputs as runScenario, a take-over that a scenario of
// its logged commands replays exactly, and the measurements a live view sees.
#include <gtest/gtest.h>

#include <cmath>

#include "TestPaths.h"
#include "harness/run/LiveRun.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"
#include "sim/ObstaclePath.h"

namespace slamsim::harness {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

ScenarioConfig livingRoomSlam(double duration) {
  return loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml",
                      {"duration=" + std::to_string(duration), "expect={}"}, kResources);
}

void expectSamePoses(const std::vector<core::StampedPose3>& a,
                     const std::vector<core::StampedPose3>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].time, b[i].time) << i;
    ASSERT_EQ(a[i].position, b[i].position) << i;
    ASSERT_EQ(a[i].orientation.coeffs(), b[i].orientation.coeffs()) << i;
  }
}

TEST(LiveRunTest, AdvancingInOddChunksGivesWhatRunScenarioGives) {
  const ScenarioConfig c = livingRoomSlam(3.0);
  const RunResult whole = runScenario(c);
  LiveRun run(c, {});
  while (!run.reachedEnd()) run.advance(37);
  EXPECT_EQ(run.stepCount(), 1500);
  run.advance(10);  // nothing past the end
  EXPECT_EQ(run.stepCount(), 1500);
  const RunResult stepped = run.finish();
  expectSamePoses(whole.ground_truth, stepped.ground_truth);
  expectSamePoses(whole.estimate, stepped.estimate);
  EXPECT_TRUE(run.driveLog().empty());  // the route follower drove; nothing to replay
}

// What the sensors see after each step is the obstacles at the run's time, wherever a chunk ends.
TEST(LiveRunTest, ObstaclesStandWhereTheirPathsHaveThemAtTheRunsTime) {
  const ScenarioConfig c = loadScenario(
      test::sourceDir() + "/scenarios/living_room_slam.yaml",
      {"duration=2", "expect={}", "obstacles={w: {kind: person, waypoints: [[2, 2], [5, 2]]}}"},
      kResources);
  ASSERT_EQ(c.obstacles.active.size(), 1u);
  const sim::ObstaclePath path(c.obstacles.active.front());
  LiveRun run(c, {});
  const mjModel* m = run.liveScene().model();
  const int body = mj_name2id(m, mjOBJ_BODY, "obstacle_w");
  ASSERT_GE(body, 0);
  for (const std::int64_t chunk : {0, 1, 36, 250}) {
    run.advance(chunk);
    const core::Pose2 expected = path.poseAt(run.time());
    EXPECT_DOUBLE_EQ(run.liveScene().data()->xpos[3 * body], expected.x) << run.time();
    EXPECT_DOUBLE_EQ(run.liveScene().data()->xpos[3 * body + 1], expected.y) << run.time();
  }
  EXPECT_GT(run.time(), 0.5);
}

TEST(LiveRunTest, ATakeOverIsLoggedAtItsTicksAndItsCommandsReplayIt) {
  ScenarioConfig c = livingRoomSlam(4.0);
  LiveRun run(c, {});
  run.advance(run.stepsFor(1.0));
  run.takeOver({0.3, 0.0, 0.0});
  run.advance(run.stepsFor(1.0) + 3);  // off the control ticks: the log still names ticks
  run.takeOver({0.0, 0.3, 0.0});
  run.advance(run.stepsFor(1.0));
  run.takeOver({});
  run.takeOver({});  // the same twist again is no new command
  while (!run.reachedEnd()) run.advance(100);
  const std::vector<sim::TimedTwist> log = run.driveLog();
  const RunResult live = run.finish();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_NEAR(log[0].time, 1.0, 1e-9);
  EXPECT_NEAR(log[1].time, 2.01, 1e-9);  // the first control tick at or after 2.006 s
  EXPECT_EQ(log[1].twist.vy, 0.3);
  for (const sim::TimedTwist& t : log) {
    EXPECT_NEAR(t.time * c.control_rate, std::round(t.time * c.control_rate), 1e-6);
  }
  // Forward in the first second of the take-over, sideways in the next (start yaw is 0).
  const auto at = [&](double t) { return live.ground_truth[static_cast<size_t>(t * 50.0)]; };
  EXPECT_GT(at(2.0).position.x() - at(1.0).position.x(), 0.15);
  EXPECT_LT(std::abs(at(2.0).position.y() - at(1.0).position.y()), 0.03);
  EXPECT_GT(at(3.0).position.y() - at(2.0).position.y(), 0.15);

  c.drive = log;
  const RunResult replay = runScenario(c);
  expectSamePoses(live.ground_truth, replay.ground_truth);
  expectSamePoses(live.estimate, replay.estimate);
}

TEST(LiveRunTest, ALiveViewKeepsTheLastScanAndAHeadlessRunDoesNot) {
  const ScenarioConfig c = livingRoomSlam(1.0);
  RunOptions viewing;
  viewing.live_view = true;
  LiveRun shown(c, viewing);
  shown.advance(shown.stepsFor(0.5));
  ASSERT_TRUE(shown.measurements().scan.has_value());
  EXPECT_EQ(shown.measurements().scan->ranges.size(), 360u);
  // The laser's frame is the mount's: above the floor, near the robot's base.
  EXPECT_GT(shown.measurements().laser_in_world.translation().z(), 0.05);
  EXPECT_FALSE(shown.onlineEstimates().empty());
  LiveRun headless(c, {});
  headless.advance(headless.stepsFor(0.5));
  EXPECT_FALSE(headless.measurements().scan.has_value());
}

}  // namespace
}  // namespace slamsim::harness
