#include <gtest/gtest.h>

#include <cstdlib>

#include "TestPaths.h"
#include "viewer/SessionScenario.h"

namespace slamsim::viewer {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());
const std::string kScenario = test::sourceDir() + "/scenarios/living_room_slam.yaml";

harness::ScenarioConfig reload(const std::string& yaml) {
  return harness::loadScenario(config::ConfigNode::loadString(yaml, "session.yaml"), "session.yaml",
                               kResources);
}

TEST(SessionScenarioTest, ExactNumbersReadBackBitForBit) {
  EXPECT_EQ(exactNumber(0.4), "0.4");
  EXPECT_EQ(exactNumber(5.0), "5");
  EXPECT_EQ(exactNumber(-0.0), "-0");
  for (double v : {0.002 * 1003, 1.0 / 3.0, 2.006, 1e-17, 123456.789}) {
    EXPECT_EQ(std::strtod(exactNumber(v).c_str(), nullptr), v) << exactNumber(v);
  }
}

TEST(SessionScenarioTest, ASessionAfterTheRouteKeepsItAndExpectsItsOwnFigures) {
  const config::ConfigNode root = config::ConfigNode::loadFile(kScenario, {"seed=7"});
  const harness::ScenarioConfig config = harness::loadScenario(root, kScenario, kResources);
  harness::RunResult result;
  result.trajectory_errors = core::TrajectoryErrors{};
  result.trajectory_errors->poses = 10;
  result.trajectory_errors->ate_rmse = 0.04;
  result.map_agreement = core::MapAgreement{};
  result.map_agreement->iou = 0.9;
  Session session{
      &root, &config, 0.002 * 2503, {{1.01, {0.4, 0.0, 0.0}}, {2.0, {0.0, 0.0, 0.0}}}, &result};
  const harness::ScenarioConfig back = reload(sessionScenarioYaml(session));
  EXPECT_EQ(back.name, "living_room_slam_session");
  EXPECT_EQ(back.seed, 7u);  // the override is part of what ran
  EXPECT_EQ(back.duration, 0.002 * 2503);
  EXPECT_EQ(back.route.waypoints, config.route.waypoints);  // followed until 1.01 s
  ASSERT_EQ(back.drive.size(), 2u);
  EXPECT_EQ(back.drive[0].time, 1.01);
  EXPECT_EQ(back.drive[0].twist.vx, 0.4);
  EXPECT_EQ(back.sensors.toJson(), config.sensors.toJson());
  EXPECT_EQ(back.slam.has_value(), config.slam.has_value());
  if (config.slam) EXPECT_EQ(back.slam->name(), config.slam->name());
  // 1.25 x 0.04 m; 0.9 x 0.9; the scenario's own route expectations are gone.
  EXPECT_DOUBLE_EQ(*back.expect.threshold("ate_rmse_max"), 0.05);
  EXPECT_DOUBLE_EQ(*back.expect.threshold("map_iou_min"), 0.81);
  EXPECT_FALSE(back.expect.threshold("route_complete").has_value());
}

TEST(SessionScenarioTest, ASessionDrivenFromItsFirstTickNeedsNoRoute) {
  const config::ConfigNode root =
      config::ConfigNode::loadFile(kScenario, {"route.control_rate=50"});
  const harness::ScenarioConfig config = harness::loadScenario(root, kScenario, kResources);
  Session session{&root, &config, 3.0, {{0.0, {0.0, 0.25, 0.0}}}, nullptr};
  const harness::ScenarioConfig back = reload(sessionScenarioYaml(session));
  EXPECT_TRUE(back.route.waypoints.empty());
  EXPECT_EQ(back.control_rate, 50.0);  // carried over from the dropped route
  EXPECT_FALSE(back.expect.threshold("ate_rmse_max").has_value());  // no figures, no expectations
  // A small ATE gets the 5 mm floor, not 1.25 x.
  harness::RunResult result;
  result.trajectory_errors = core::TrajectoryErrors{};
  result.trajectory_errors->poses = 3;
  result.trajectory_errors->ate_rmse = 0.002;
  session.result = &result;
  EXPECT_DOUBLE_EQ(*reload(sessionScenarioYaml(session)).expect.threshold("ate_rmse_max"), 0.007);
}

// A scenario driven by commands alone, its session ended before the first one: still a
// scenario, the robot standing still throughout.
TEST(SessionScenarioTest, ASessionThatNeverReachedItsCommandsStandsStill) {
  const std::string text =
      "name: driven\nworld: living_room\nduration: 10\nstart: {x: 0.95, y: 1.2}\n"
      "drive: {commands: [[5, 0.3, 0, 0]], control_rate: 50}\n";
  const config::ConfigNode root = config::ConfigNode::loadString(text, "driven.yaml");
  const harness::ScenarioConfig config = harness::loadScenario(root, "driven.yaml", kResources);
  Session session{&root, &config, 2.0, {}, nullptr};
  const harness::ScenarioConfig back = reload(sessionScenarioYaml(session));
  ASSERT_EQ(back.drive.size(), 1u);
  EXPECT_EQ(back.drive[0].time, 0.0);
  EXPECT_EQ(back.drive[0].twist.vx, 0.0);
  EXPECT_EQ(back.control_rate, 50.0);
  EXPECT_EQ(back.duration, 2.0);
}

}  // namespace
}  // namespace slamsim::viewer
