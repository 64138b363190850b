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

TEST(FaultPlanTest, ShippedFaultScenariosHaveEveryFaultType) {
  const ScenarioConfig c = load({});
  std::set<std::string> types;
  for (const Fault& f : c.faults.faults) types.insert(f.typeName());
  EXPECT_EQ(types.size(), 9u);  // every sensor and transport fault
  for (const char* odometry : {"stall", "spike"}) {
    const std::string path =
        test::sourceDir() + "/scenarios/living_room_odometry_" + odometry + ".yaml";
    for (const Fault& f : loadScenario(path, {}, kResources).faults.faults) {
      EXPECT_TRUE(f.isOdometry()) << path;
      types.insert(f.typeName());
    }
  }
  EXPECT_EQ(types.size(), 11u);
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

// A stall and a spike on the wheel odometry, added to the shipped scenario.
std::vector<std::string> odometryFaults() {
  return {"faults.frozen.type=odometry_stall",
          "faults.frozen.start=20",
          "faults.frozen.end=22",
          "faults.frozen.probability=0.5",
          "faults.frozen.messages=4",
          "faults.jolt.type=odometry_spike",
          "faults.jolt.start=30",
          "faults.jolt.end=31",
          "faults.jolt.probability=1",
          "faults.jolt.translation=0.5",
          "faults.jolt.rotation=1.48"};
}

std::vector<std::string> with(std::vector<std::string> base, const std::string& more) {
  base.push_back(more);
  return base;
}

TEST(FaultPlanTest, OdometryFaultsActOnTheEncodersOdometryAndEchoBack) {
  const ScenarioConfig c = load(odometryFaults());
  const Fault& stall = c.faults.faults[c.faults.faults.size() - 2];
  const Fault& spike = c.faults.faults.back();
  EXPECT_EQ(stall.type, FaultType::kOdometryStall);
  EXPECT_EQ(stall.sensor, "encoders");  // the one stream of odometry, by default
  EXPECT_EQ(stall.stream, core::MessageKind::kOdometry);
  EXPECT_EQ(stall.messages, 4);
  EXPECT_DOUBLE_EQ(stall.probability, 0.5);
  EXPECT_EQ(spike.type, FaultType::kOdometrySpike);
  EXPECT_DOUBLE_EQ(spike.translation, 0.5);
  EXPECT_DOUBLE_EQ(spike.rotation, 1.48);
  EXPECT_FALSE(spike.isTransport());
  const nlohmann::ordered_json echo = c.toJson()["faults"];
  EXPECT_EQ(echo["frozen"].dump(),
            R"({"type":"odometry_stall","start":20.0,"end":22.0,"settle":10.0,)"
            R"("stream":"encoders","probability":0.5,"messages":4})");
  EXPECT_EQ(echo["jolt"]["rotation"], 1.48);
  const ScenarioConfig again = load({"faults=" + echo.dump()});
  EXPECT_EQ(again.toJson()["faults"].dump(), echo.dump());
}

TEST(FaultPlanTest, BadOdometryFaultsNameTheirKey) {
  const std::vector<std::string> ok = odometryFaults();
  expectRejected(with(ok, "faults.frozen.messages=0"), "faults.frozen.messages: must be in [1");
  expectRejected(with(ok, "faults.frozen.messages=2.5"),
                 "faults.frozen.messages: expected an integer");
  expectRejected(with(ok, "faults.jolt.translation=-0.1"), "faults.jolt.translation: must be in");
  expectRejected(with(ok, "faults.jolt.rotation=-1"), "faults.jolt.rotation: must be in");
  expectRejected(with(ok, "faults.jolt.rotation=4"), "faults.jolt.rotation: must be in");
  expectRejected(with(ok, "faults.frozen.stream=imu"), "faults.frozen.stream: unknown value 'imu'");
  expectRejected(with(ok, "faults.jolt.stream=lidar2d"), "faults.jolt.stream: unknown value");
  expectRejected(with(ok, "faults.jolt.size=1"), "faults.jolt.size: unknown key");
  expectRejected({"faults.x.type=odometry_stall", "faults.x.start=1", "faults.x.end=2",
                  "faults.x.probability=1"},
                 "faults.x.messages: missing required key for odometry_stall");
  expectRejected({"faults.x.type=odometry_spike", "faults.x.start=1", "faults.x.end=2",
                  "faults.x.probability=1", "faults.x.translation=0.1"},
                 "faults.x.rotation: missing required key for odometry_spike");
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
