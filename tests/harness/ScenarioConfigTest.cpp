#include <gtest/gtest.h>

#include <set>

#include "TestPaths.h"
#include "config/ConfigNode.h"
#include "harness/scenario/ScenarioConfig.h"
#include "harness/scenario/SensorRegistry.h"
#include "slam_core/fusion/InertialOdometryEkf2d.h"

namespace slamsim::harness {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

std::string scenarioPath() { return test::sourceDir() + "/scenarios/living_room_loop.yaml"; }

TEST(ScenarioConfigTest, DefaultScenarioLoadsWithItsValues) {
  const ScenarioConfig c = loadScenario(scenarioPath(), {}, kResources);
  EXPECT_EQ(c.name, "living_room_loop");
  EXPECT_EQ(c.world, "living_room");
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.physics.dt, 0.002);
  EXPECT_EQ(c.route.laps, 2);
  EXPECT_EQ(c.route.waypoints.size(), 5u);
  ASSERT_TRUE(c.expect.threshold("route_end_error_max").has_value());
  EXPECT_DOUBLE_EQ(*c.expect.threshold("route_end_error_max"), 0.05);
}

TEST(ScenarioConfigTest, OverridesReachTheEffectiveConfig) {
  const ScenarioConfig c =
      loadScenario(scenarioPath(), {"route.speed=0.3", "seed=7", "physics.dt=0.001"}, kResources);
  EXPECT_DOUBLE_EQ(c.route.speed, 0.3);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_DOUBLE_EQ(c.toJson()["physics"]["dt"].get<double>(), 0.001);
}

TEST(ScenarioConfigTest, BadOverrideNamesTheOverride) {
  try {
    loadScenario(scenarioPath(), {"route.speed=fast"}, kResources);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set route.speed=fast: route.speed: expected a number, got 'fast'");
  }
}

TEST(ScenarioConfigTest, SensorRateAbovePhysicsRateIsRejected) {
  EXPECT_THROW(loadScenario(scenarioPath(), {"sensors.imu.rate=1000"}, kResources),
               config::ConfigError);
  EXPECT_NO_THROW(loadScenario(scenarioPath(), {"sensors.imu.rate=500"}, kResources));
}

// ekf_lei's IMU model: defaults unless slam.imu_noise says otherwise, echoed in run.json.
TEST(ScenarioConfigTest, EkfLeiImuModelIsReadAndEchoed) {
  const std::string path = test::sourceDir() + "/scenarios/office_corridor_slam.yaml";
  const ScenarioConfig defaults = loadScenario(path, {}, kResources);
  const auto default_noise = defaults.toJson()["slam"]["imu_noise"];
  EXPECT_EQ(default_noise["accel_noise_density"], core::InertialNoise{}.accel_noise_density);
  const ScenarioConfig c = loadScenario(
      path, {"slam.imu_noise={accel_noise_density: 0.5, initial_gyro_bias_sigma: 1e-4}"},
      kResources);
  const auto noise = c.toJson()["slam"]["imu_noise"];
  EXPECT_EQ(noise["accel_noise_density"], 0.5);
  EXPECT_EQ(noise["initial_gyro_bias_sigma"], 1e-4);
  EXPECT_EQ(noise["gyro_noise_density"], core::InertialNoise{}.gyro_noise_density);
  EXPECT_FALSE(loadScenario(path, {"slam.pipeline=lidar_odom"}, kResources)
                   .toJson()["slam"]
                   .contains("imu_noise"));
}

TEST(ScenarioConfigTest, EveryShippedScenarioIsValid) {
  for (const std::string& s : kResources.scenarios()) {
    EXPECT_NO_THROW(loadScenario(test::sourceDir() + "/" + s, {}, kResources)) << s;
  }
}

// The sensors run.json echoes, given back as the scenario's sensors, give the same sensors and
// the same effective config; between them the shipped scenarios use every registered sensor.
TEST(ScenarioConfigTest, EveryShippedScenarioReadsBackItsEchoedSensors) {
  std::set<std::string> used;
  for (const std::string& s : kResources.scenarios()) {
    const std::string path = test::sourceDir() + "/" + s;
    const ScenarioConfig first = loadScenario(path, {}, kResources);
    const nlohmann::ordered_json sensors = first.toJson()["sensors"];
    for (const auto& [name, echo] : sensors.items()) {
      if (name != "raycaster") used.insert(name);  // a choice of the section, not a sensor
    }
    const ScenarioConfig again = loadScenario(path, {"sensors=" + sensors.dump()}, kResources);
    EXPECT_EQ(again.toJson()["sensors"].dump(), sensors.dump()) << s;
    EXPECT_EQ(again.toJson().dump(), first.toJson().dump()) << s;
  }
  const std::vector<std::string> names = SensorRegistry::instance().names();
  EXPECT_EQ(used, std::set<std::string>(names.begin(), names.end()));
}

// physics: and expect: read back from their echo, with defaults and with every key changed; a
// floor friction of 0 (the models' own) is not echoed.
TEST(ScenarioConfigTest, PhysicsAndExpectReadBackFromTheirEcho) {
  const auto roundTrip = [](const std::vector<std::string>& overrides) {
    const ScenarioConfig c = loadScenario(scenarioPath(), overrides, kResources);
    const nlohmann::ordered_json echo = c.toJson();
    std::vector<std::string> again = {"physics=" + echo["physics"].dump(),
                                      "expect=" + echo["expect"].dump()};
    const ScenarioConfig back = loadScenario(scenarioPath(), again, kResources);
    EXPECT_EQ(back.toJson()["physics"], echo["physics"]);
    EXPECT_EQ(back.toJson()["expect"], echo["expect"]);
    return echo;
  };
  const nlohmann::ordered_json defaults = roundTrip({});
  EXPECT_FALSE(defaults["physics"].contains("floor_friction"));
  EXPECT_EQ(defaults["physics"]["integrator"], "euler");
  const nlohmann::ordered_json changed = roundTrip(
      {"physics.dt=0.001", "physics.integrator=implicit", "physics.solver_iterations=20",
       "physics.solver=cg", "physics.tolerance=1e-6", "physics.cone=elliptic",
       "physics.prune_contact_pairs=false", "physics.jacobian=dense", "physics.floor_friction=0.4",
       "expect.route_complete=false", "expect.route_end_error_max=0.2"});
  EXPECT_EQ(changed["physics"]["integrator"], "implicit");
  EXPECT_EQ(changed["physics"]["cone"], "elliptic");
  EXPECT_EQ(changed["physics"]["floor_friction"], 0.4);
  EXPECT_EQ(changed["expect"]["route_complete"], false);
  EXPECT_EQ(changed["expect"]["route_end_error_max"], 0.2);
}

// route: and drive: read back from their echo: a route with checkpoints, a fixed yaw (0 is set,
// and echoed) and commands after it.
TEST(ScenarioConfigTest, RouteAndDriveReadBackFromTheirEcho) {
  const std::string path = test::sourceDir() + "/scenarios/office_corridor.yaml";
  const auto roundTrip = [&](const std::vector<std::string>& overrides) {
    const ScenarioConfig c = loadScenario(path, overrides, kResources);
    const nlohmann::ordered_json echo = c.toJson();
    const ScenarioConfig back = loadScenario(
        path, {"route=" + echo["route"].dump(), "drive=" + echo["drive"].dump()}, kResources);
    EXPECT_EQ(back.toJson()["route"], echo["route"]);
    EXPECT_EQ(back.toJson()["drive"], echo["drive"]);
    EXPECT_EQ(back.route.fixed_yaw, c.route.fixed_yaw);
    EXPECT_EQ(back.route.checkpoints.size(), c.route.checkpoints.size());
    EXPECT_EQ(back.drive.size(), c.drive.size());
    return echo;
  };
  const nlohmann::ordered_json route =
      roundTrip({"route.fixed_yaw=0", "route.laps=1", "route.control_rate=50",
                 "route.checkpoints=[{waypoint: 0, dwell: 2}, {waypoint: 1}]",
                 "drive.commands=[[150, 0.2, 0, 0], [160.5, 0, -0.3, 0.5]]"});
  EXPECT_EQ(route["route"]["heading"], "fixed");
  EXPECT_EQ(route["route"]["fixed_yaw"], 0.0);
  EXPECT_EQ(route["route"]["checkpoints"][1]["dwell"], sim::RouteCheckpoint{}.dwell);
  EXPECT_EQ(route["route"]["control_rate"], 50.0);
  EXPECT_EQ(route["drive"]["commands"][1], nlohmann::ordered_json({160.5, 0.0, -0.3, 0.5}));
  EXPECT_FALSE(route["drive"].contains("control_rate"));  // the route's holds
  // The keys in the order run.json has always had them (sweeps hash it).
  std::vector<std::string> keys;
  for (const auto& [key, value] : route["route"].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"waypoints", "closed", "laps", "speed", "acceleration",
                                            "yaw_rate", "lookahead", "goal_tolerance", "heading",
                                            "control_rate", "fixed_yaw", "checkpoints"}));
  const nlohmann::ordered_json plain = loadScenario(path, {}, kResources).toJson();
  EXPECT_FALSE(plain["route"].contains("fixed_yaw"));
  EXPECT_FALSE(plain["route"].contains("checkpoints"));
}

TEST(ScenarioConfigTest, RaycasterDefaultsToEmbreeAndEchoesTheChoice) {
  const std::string path = test::sourceDir() + "/scenarios/living_room_slam.yaml";
  const ScenarioConfig embree = loadScenario(path, {}, kResources);
  EXPECT_EQ(embree.sensors.raycaster, sensors::RayCasterBackend::kEmbree);
  EXPECT_EQ(embree.toJson()["sensors"]["raycaster"], "embree");
  const ScenarioConfig mujoco = loadScenario(path, {"sensors.raycaster=mujoco"}, kResources);
  EXPECT_EQ(mujoco.sensors.raycaster, sensors::RayCasterBackend::kMujoco);
  EXPECT_EQ(mujoco.toJson()["sensors"]["raycaster"], "mujoco");
}

// A scenario driven by recorded commands alone (a saved viewer session).
const char* kDriven = R"(
name: driven
world: living_room
duration: 2
start: {x: 0.95, y: 1.2}
drive:
  commands: [[0, 0.2, 0, 0], [1.25, 0, -0.3, 0.5]]
)";

ScenarioConfig loadText(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return loadScenario(config::ConfigNode::loadString(text, "driven.yaml", overrides), "driven.yaml",
                      kResources);
}

std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    loadText(text, overrides);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfigTest, DriveCommandsAreReadAndEchoedInPlaceOfARoute) {
  const ScenarioConfig c = loadText(kDriven);
  EXPECT_TRUE(c.route.waypoints.empty());
  ASSERT_EQ(c.drive.size(), 2u);
  EXPECT_EQ(c.drive[1].time, 1.25);
  EXPECT_EQ(c.drive[1].twist.vy, -0.3);
  EXPECT_EQ(c.drive[1].twist.wz, 0.5);
  const nlohmann::ordered_json j = c.toJson();
  EXPECT_FALSE(j.contains("route"));
  EXPECT_EQ(j["drive"]["commands"][1][0], 1.25);
  EXPECT_EQ(j["drive"]["control_rate"], 100.0);
}

// Commands alone read back from their echo, with their own control_rate.
TEST(ScenarioConfigTest, DriveAloneReadsBackFromItsEcho) {
  const nlohmann::ordered_json echo = loadText(kDriven, {"drive.control_rate=25"}).toJson();
  EXPECT_EQ(echo["drive"]["control_rate"], 25.0);
  const ScenarioConfig back = loadText(kDriven, {"drive=" + echo["drive"].dump()});
  EXPECT_EQ(back.control_rate, 25.0);
  EXPECT_EQ(back.toJson()["drive"], echo["drive"]);
  EXPECT_EQ(back.toJson().dump(), echo.dump());
}

TEST(ScenarioConfigTest, DriveCommandsAfterARouteKeepTheRoute) {
  const ScenarioConfig c =
      loadScenario(scenarioPath(), {"drive.commands=[[3, 0, 0, 0]]"}, kResources);
  EXPECT_FALSE(c.route.waypoints.empty());
  ASSERT_EQ(c.drive.size(), 1u);
  EXPECT_TRUE(c.toJson().contains("route"));
  EXPECT_FALSE(c.toJson()["drive"].contains("control_rate"));  // the route's holds
}

TEST(ScenarioConfigTest, BadDriveCommandsNameTheirRow) {
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[[0, 0, 0]]"})
                .find("drive.commands[0]: expected a row [t, vx, vy, wz]"),
            std::string::npos);
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[[0, 0, 0, 0], [3, 0, 0, 0]]"})
                .find("commands[1]: time 3 s lies outside the run"),
            std::string::npos);
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[[1, 0, 0, 0], [1, 0, 0, 0]]"})
                .find("not later than the command before"),
            std::string::npos);
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[[0, 2.5, 0, 0]]"}).find("speeds must lie within"),
            std::string::npos);
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[[0, 0, 0, 11]]"}).find("yaw rate must lie"),
            std::string::npos);
  EXPECT_NE(errorOf(kDriven, {"drive.commands=[]"}).find("at least one"), std::string::npos);
  // With a route, its control_rate is the drive's too.
  try {
    loadScenario(scenarioPath(), {"drive.commands=[[3, 0, 0, 0]]", "drive.control_rate=50"},
                 kResources);
    ADD_FAILURE() << "drive.control_rate beside a route was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("route.control_rate sets the rate for both"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(errorOf(kDriven, {"expect.route_complete=true"}).find("needs a route"),
            std::string::npos);
  // A scenario with neither a route nor commands still asks for its route.
  EXPECT_NE(errorOf("name: x\nworld: living_room\nduration: 1\nstart: {x: 0.95, y: 1.2}\n")
                .find("route: missing required section"),
            std::string::npos);
}

// Checks across route keys, made once the route is read, name the key and its place.
TEST(ScenarioConfigTest, BadRoutesNameTheirKey) {
  const auto routed = [](const std::string& checkpoints) {
    return "name: routed\nworld: living_room\nduration: 5\nstart: {x: 1.0, y: 1.2}\nroute:\n"
           "  waypoints: [[2.0, 1.2], [2.0, 2.0]]\n  checkpoints:\n    - {waypoint: 1}\n    - " +
           checkpoints + "\n";
  };
  EXPECT_EQ(errorOf(routed("{waypoint: 2, dwell: 1.0}")),
            "driven.yaml:9:8: route.checkpoints[1].waypoint: must be in [0, 1], got 2");
  EXPECT_EQ(errorOf(routed("{waypoint: -1}")),
            "driven.yaml:9:8: route.checkpoints[1].waypoint: must be in [0, 1], got -1");
  EXPECT_EQ(errorOf(routed("{dwell: 1}")),
            "driven.yaml:9:7: route.checkpoints[1].waypoint: missing required key");
  const std::string valid = routed("{waypoint: 0}");
  EXPECT_EQ(errorOf(valid, {"route.fixed_yaw=0.5"}),
            "--set route.fixed_yaw=0.5: route.fixed_yaw: only applies with heading: fixed");
  EXPECT_EQ(errorOf(valid, {"route.closed=false", "route.laps=3"}),
            "--set route.laps=3: route.laps: more than one lap needs closed: true");
  const ScenarioConfig fixed = loadText(valid, {"route.heading=fixed", "route.fixed_yaw=0.5"});
  EXPECT_EQ(fixed.route.fixed_yaw, 0.5);
  EXPECT_EQ(fixed.route.checkpoints.size(), 2u);
}

}  // namespace
}  // namespace slamsim::harness
