#include <gtest/gtest.h>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "harness/faults/FaultPlan.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::harness {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

std::string faultScenario() { return test::sourceDir() + "/scenarios/living_room_faults.yaml"; }

ScenarioConfig load(const std::vector<std::string>& overrides) {
  return loadScenario(faultScenario(), overrides, kResources);
}

TEST(FaultPlanTest, ShippedFaultScenarioHasEveryFaultType) {
  const ScenarioConfig c = load({});
  std::set<std::string> types;
  for (const Fault& f : c.faults.faults) types.insert(f.typeName());
  EXPECT_EQ(types.size(), 9u);
  const Fault& slip = c.faults.faults[3];
  EXPECT_EQ(slip.name, "wheel_slip");
  EXPECT_EQ(slip.type, FaultType::kEncoderSlip);
  EXPECT_EQ(slip.wheel, FaultWheel::kFrontLeft);
  EXPECT_DOUBLE_EQ(slip.slip, 0.4);
  EXPECT_DOUBLE_EQ(slip.start, 40.0);
  EXPECT_DOUBLE_EQ(slip.end, 48.0);
  EXPECT_DOUBLE_EQ(slip.settle, 10.0);
  EXPECT_TRUE(c.faults.hasTransportFaults());
}

TEST(FaultPlanTest, EchoReadsBackToTheSamePlan) {
  const ScenarioConfig first = load({});
  const nlohmann::ordered_json echo = first.toJson()["faults"];
  const ScenarioConfig again = load({"faults=" + echo.dump()});
  EXPECT_EQ(again.toJson()["faults"].dump(), echo.dump());
}

TEST(FaultPlanTest, EachKeyIsReachableWithSet) {
  const ScenarioConfig c = load({"faults.lidar_dark.end=14.5", "faults.scans_lost.probability=1"});
  EXPECT_DOUBLE_EQ(c.faults.faults[0].end, 14.5);
  EXPECT_DOUBLE_EQ(c.faults.faults[9].probability, 1.0);
}

TEST(FaultPlanTest, ScenariosWithoutFaultsEchoNone) {
  const ScenarioConfig c =
      loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml", {}, kResources);
  EXPECT_TRUE(c.faults.empty());
  EXPECT_FALSE(c.toJson().contains("faults"));
}

void expectRejected(const std::vector<std::string>& overrides, const std::string& text) {
  try {
    load(overrides);
    ADD_FAILURE() << "accepted: " << overrides.back();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(FaultPlanTest, BadFaultsNameTheirKey) {
  expectRejected({"faults.x.type=melt", "faults.x.start=1", "faults.x.end=2"},
                 "faults.x.type: unknown value 'melt'");
  expectRejected(
      {"faults.x.type=drop", "faults.x.start=1", "faults.x.end=2", "faults.x.stream=imu"},
      "faults.x.probability: missing required key for drop");
  expectRejected({"faults.lidar_dark.end=5"}, "faults.lidar_dark.end: must be after start");
  expectRejected({"faults.lidar_dark.end=500"}, "faults.lidar_dark.end: is after the run ends");
  expectRejected({"faults.imu_spikes.probability=1.5"}, "faults.imu_spikes.probability");
  expectRejected({"faults.lidar_dark.wheel=all"}, "faults.lidar_dark.wheel");
  expectRejected({"sensors.imu.enabled=false", "slam.pipeline=graph"},
                 "imu_spikes acts on sensors.imu, which is not enabled");
  // Transport faults name a sensor whose messages pipelines may take, and an enabled one.
  const std::vector<std::string> drop = {"faults.x.type=drop", "faults.x.start=1", "faults.x.end=2",
                                         "faults.x.probability=0.5"};
  std::vector<std::string> camera = drop;
  camera.push_back("faults.x.stream=rgbd");
  expectRejected(camera, "faults.x.stream: unknown value 'rgbd'");
  std::vector<std::string> lidar3d = drop;
  lidar3d.push_back("faults.x.stream=lidar3d");
  expectRejected(lidar3d, "drop acts on sensors.lidar3d, which is not enabled");
  expectRejected({"faults.lidar_dark.sensor=imu"}, "faults.lidar_dark.sensor: unknown value 'imu'");
}

TEST(FaultPlanTest, TransportFaultsActOnTheStreamOfTheSensorTheyName) {
  const ScenarioConfig c = load({"faults.x.type=delay", "faults.x.start=1", "faults.x.end=2",
                                 "faults.x.stream=total_station", "faults.x.delay=0.5"});
  const Fault& f = c.faults.faults.back();
  EXPECT_EQ(f.sensor, "total_station");
  EXPECT_EQ(f.stream, core::MessageKind::kTotalStation);
  EXPECT_EQ(c.faults.toJson()["x"]["stream"], "total_station");
}

}  // namespace
}  // namespace slamsim::harness
