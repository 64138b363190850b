#include <gtest/gtest.h>

#include <map>

#include "TestPaths.h"
#include "harness/scenario/SensorRegistry.h"
#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sim/ResourceLocator.h"

namespace slamsim::harness {
namespace {

using config::ConfigError;
using config::ConfigNode;

constexpr double kPhysicsRate = 500.0;

SensorReadContext context() {
  const sim::ResourceLocator resources(test::sourceDir());
  return {kPhysicsRate, "living_room", resources.worldDir("living_room")};
}

// Reads a `sensors:` section holding the entry's sensor and returns the sensor's echo.
std::optional<nlohmann::ordered_json> readEcho(const SensorEntry& entry, const std::string& yaml,
                                               const std::vector<std::string>& set = {}) {
  const ConfigNode section = ConfigNode::loadString(yaml, "sensors.yaml", set);
  SensorsConfig out;
  entry.read(section, context(), out);
  section.done();
  return entry.echo(out);
}

// `{name: echo}`: a sensors section that holds one echo (JSON is YAML).
std::string sectionOf(const std::string& name, const nlohmann::ordered_json& echo) {
  return nlohmann::ordered_json{{name, echo}}.dump();
}

// A key of each sensor set away from its default, by dotted key.
struct Change {
  std::string key;
  nlohmann::ordered_json value;
};
const std::map<std::string, std::vector<Change>>& nonDefaultValues() {
  static const std::map<std::string, std::vector<Change>> changes = {
      {"lidar2d", {{"rate", 8.0}, {"motion_distortion", false}, {"noise.outlier", 0.25}}},
      {"lidar3d", {{"pattern", "rosette"}, {"rings", 32}, {"noise.dropout", 0.125}}},
      {"rgbd", {{"camera", "front"}, {"width", 320}, {"noise.grazing_angle_deg", 75.0}}},
      {"imu",
       {{"mount", "base"}, {"noise.gyro_saturation", 4.5}, {"noise.accel_random_walk", 1e-3}}},
      {"encoders", {{"ticks_per_rev", 2048}, {"noise.missed_tick", 0.01}}},
      {"total_station",
       {{"station", "TS1"}, {"survey_control_points", false}, {"noise.distance_sigma_ppm", 1.5}}},
  };
  return changes;
}

std::string pointer(const std::string& dotted) {
  std::string p = "/" + dotted;
  for (char& c : p) c = c == '.' ? '/' : c;
  return p;
}

TEST(SensorRegistryTest, KnowsEverySensorByNameInEchoOrder) {
  const SensorRegistry& r = SensorRegistry::instance();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"lidar2d", "lidar3d", "rgbd", "imu", "encoders",
                                                 "total_station"}));
  for (const std::string& n : r.names()) EXPECT_EQ(r.find(n).name, n);
  EXPECT_FALSE(r.has("sonar"));
  EXPECT_THROW(r.find("sonar"), ConfigError);
}

// read defaults -> echo -> read the echo -> echo gives the same JSON, for every sensor.
TEST(SensorRegistryTest, DefaultsRoundTripThroughTheirEcho) {
  for (const SensorEntry& entry : SensorRegistry::instance().entries()) {
    const auto echoed = readEcho(entry, sectionOf(entry.name, nlohmann::ordered_json::object()));
    ASSERT_TRUE(echoed) << entry.name;
    EXPECT_TRUE(echoed->contains("rate")) << entry.name;
    EXPECT_TRUE(echoed->at("noise").is_object()) << entry.name;
    const auto again = readEcho(entry, sectionOf(entry.name, *echoed));
    ASSERT_TRUE(again) << entry.name;
    EXPECT_EQ(again->dump(), echoed->dump()) << entry.name;
  }
}

// A value away from its default reaches the echo and survives reading the echo back.
TEST(SensorRegistryTest, NonDefaultValuesSurviveTheRoundTrip) {
  for (const SensorEntry& entry : SensorRegistry::instance().entries()) {
    const auto it = nonDefaultValues().find(entry.name);
    ASSERT_NE(it, nonDefaultValues().end()) << entry.name << " needs a row in nonDefaultValues()";
    const std::string empty = sectionOf(entry.name, nlohmann::ordered_json::object());
    const auto defaults = readEcho(entry, empty);
    std::vector<std::string> set;
    for (const Change& c : it->second) {
      const std::string value = c.value.is_string() ? c.value.get<std::string>() : c.value.dump();
      set.push_back(entry.name + "." + c.key + "=" + value);
    }
    const auto changed = readEcho(entry, empty, set);
    ASSERT_TRUE(defaults && changed) << entry.name;
    for (const Change& c : it->second) {
      const nlohmann::ordered_json::json_pointer at(pointer(c.key));
      EXPECT_NE(defaults->at(at), c.value) << entry.name << "." << c.key << " is its default";
      EXPECT_EQ(changed->at(at), c.value) << entry.name << "." << c.key;
    }
    const auto again = readEcho(entry, sectionOf(entry.name, *changed));
    ASSERT_TRUE(again) << entry.name;
    EXPECT_EQ(again->dump(), changed->dump()) << entry.name;
  }
}

// enabled: false leaves the sensor out of the config and the echo, but its keys are checked.
TEST(SensorRegistryTest, DisabledSensorIsValidatedButNotEchoed) {
  for (const SensorEntry& entry : SensorRegistry::instance().entries()) {
    EXPECT_FALSE(readEcho(entry, "{" + entry.name + ": {enabled: false}}")) << entry.name;
    EXPECT_THROW(readEcho(entry, "{" + entry.name + ": {enabled: false, typo: 1}}"), ConfigError)
        << entry.name;
    EXPECT_THROW(readEcho(entry, "{" + entry.name + ": {noise: {typo: 1}}}"), ConfigError)
        << entry.name;
  }
}

std::string errorOf(const SensorEntry& entry, const std::string& yaml) {
  try {
    readEcho(entry, yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SensorRegistryTest, RateAbovePhysicsRateIsRejected) {
  for (const SensorEntry& entry : SensorRegistry::instance().entries()) {
    const std::string message = errorOf(entry, "{" + entry.name + ": {rate: 501}}");
    EXPECT_NE(message.find(entry.name + ".rate: must be in (0, 500], got 501"), std::string::npos)
        << message;
    EXPECT_NE(errorOf(entry, "{" + entry.name + ": {rate: 0}}").find("must be in (0, 500]"),
              std::string::npos)
        << entry.name;
    EXPECT_EQ(errorOf(entry, "{" + entry.name + ": {rate: 500}}"), "no error") << entry.name;
  }
}

TEST(SensorRegistryTest, ChecksAcrossKeysNameTheKey) {
  const SensorRegistry& r = SensorRegistry::instance();
  EXPECT_NE(errorOf(r.find("lidar2d"), "{lidar2d: {range_min: 20}}")
                .find("lidar2d.range_max: must be greater than range_min"),
            std::string::npos);
  EXPECT_NE(errorOf(r.find("lidar3d"), "{lidar3d: {vertical_min_deg: 20}}")
                .find("lidar3d.vertical_max_deg: must not be below vertical_min_deg"),
            std::string::npos);
  EXPECT_NE(errorOf(r.find("rgbd"), "{rgbd: {range_max: 0.1}}")
                .find("rgbd.range_max: must be greater than range_min"),
            std::string::npos);
  EXPECT_NE(errorOf(r.find("lidar3d"), "{lidar3d: {pattern: spiral}}")
                .find("unknown value 'spiral' (expected one of: spinning, rosette)"),
            std::string::npos);
  EXPECT_NE(errorOf(r.find("total_station"), "{total_station: {station: TS9}}")
                .find("total_station.station: no station 'TS9'"),
            std::string::npos);
}

// Each enabled sensor's config is kept under its name with its own type; asking for it with
// another type is a programming error, not a silent "not enabled".
TEST(SensorRegistryTest, SensorsConfigKeepsEachSensorUnderItsName) {
  SensorsConfig sensors;
  EXPECT_FALSE(sensors.enabled("imu"));
  EXPECT_EQ(sensors.find<sensors::ImuConfig>("imu"), nullptr);
  sensors::ImuConfig imu;
  imu.rate = 123.0;
  sensors.enable("imu", imu);
  ASSERT_NE(sensors.find<sensors::ImuConfig>("imu"), nullptr);
  EXPECT_EQ(sensors.find<sensors::ImuConfig>("imu")->rate, 123.0);
  EXPECT_TRUE(sensors.enabled("imu"));
  EXPECT_FALSE(sensors.enabled("lidar2d"));
  EXPECT_THROW(sensors.find<sensors::Lidar2dConfig>("imu"), std::logic_error);
  const SensorsConfig copy = sensors;
  EXPECT_EQ(copy.find<sensors::ImuConfig>("imu")->rate, 123.0);
}

}  // namespace
}  // namespace slamsim::harness
