#include "harness/SensorRegistry.h"

#include "sensors_sim/Survey.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;

// The total station also needs the world's survey and, when one is named, its station.
SensorEntry totalStationEntry() {
  SensorEntry entry = makeSensorEntry("total_station", &SensorsConfig::total_station);
  entry.read = [name = entry.name](const ConfigNode& section, const SensorReadContext& context,
                                   SensorsConfig& out) {
    const ConfigNode node = section.child(name);
    const bool enabled = node.getBool("enabled", true);
    const auto value = readSensorConfig<sensors::TotalStationConfig>(node, context.physics_rate);
    const std::string survey = context.world_dir + "/survey.yaml";
    if (!sim::fileExists(survey)) {
      section.fail(name, "world '" + context.world + "' has no survey.yaml for a total station");
    }
    const sensors::Survey parsed = sensors::Survey::load(survey);
    if (!value.station.empty() && parsed.station(value.station) == nullptr) {
      node.fail("station", "no station '" + value.station + "' in " + survey);
    }
    if (parsed.stations.empty()) section.fail(name, survey + " lists no station");
    if (enabled) {
      out.total_station = value;
      out.survey_yaml = survey;
    }
  };
  return entry;
}

SensorRegistry makeRegistry() {
  SensorRegistry r;
  // One line per sensor: its key under `sensors:` and where SensorsConfig keeps it.
  r.add(makeSensorEntry("lidar2d", &SensorsConfig::lidar2d));
  r.add(makeSensorEntry("lidar3d", &SensorsConfig::lidar3d));
  r.add(makeSensorEntry("rgbd", &SensorsConfig::rgbd));
  r.add(makeSensorEntry("imu", &SensorsConfig::imu));
  r.add(makeSensorEntry("encoders", &SensorsConfig::encoders));
  r.add(totalStationEntry());
  return r;
}

}  // namespace

const SensorRegistry& SensorRegistry::instance() {
  static const SensorRegistry registry = makeRegistry();
  return registry;
}

}  // namespace slamsim::harness
