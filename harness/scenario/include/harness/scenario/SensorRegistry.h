#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "config/ConfigFields.h"
#include "config/NamedRegistry.h"
#include "harness/faults/FaultPlan.h"
#include "harness/scenario/SensorWiring.h"
#include "harness/scenario/SensorsConfig.h"

namespace slamsim::harness {

// What a sensor's keys are checked against beyond their own ranges.
struct SensorReadContext {
  double physics_rate = 0.0;  // Hz; no sensor samples faster
  std::string world;          // the scenario's world
  std::string world_dir;      // its directory (survey.yaml)
};

// One registered sensor: its key under `sensors:`, its reader and its echo. The typed config
// lives in SensorsConfig under the sensor's name; these two functions and `attach` are the only
// code that knows its type.
struct SensorEntry {
  std::string name;
  // Reads and validates the sensor's key of `section` (the `sensors:` section; a disabled
  // sensor is validated too, so a typo never hides behind enabled: false) and stores its config
  // in `out` when it is enabled.
  std::function<void(const config::ConfigNode& section, const SensorReadContext& context,
                     SensorsConfig& out)>
      read;
  // The sensor's keys and values for run.json; nothing when it is not enabled. Reading the echo
  // back gives the same config.
  std::function<std::optional<nlohmann::ordered_json>(const SensorsConfig& enabled)> echo;
  // Whether the scenario enables it.
  std::function<bool(const SensorsConfig& sensors)> enabled;
  // What it contributes to a run: the SLAM message its readings become (none for a sensor that
  // is only recorded), whether a pipeline may be handed that message (a scenario's pipeline may
  // need it, transport faults may act on it), and the sensor faults that act on it.
  std::optional<core::MessageKind> message;
  bool pipeline_input = false;
  std::vector<FaultType> faults;
  // What a recording of it holds under DIR/sensors/ (docs/RECORDING.md): files, and folders
  // written with a trailing '/'. Files several sensors write to (log.clf) are listed by each.
  std::vector<std::string> recorded;
  // Observers of lower rank run first within a physics step (encoders before the lidar, so a
  // scan sees the odometry of its own step).
  int lockstep_rank = 0;
  // Builds the sensor when it is enabled and registers its observer, which records each
  // measurement and hands it to the run; does nothing when it is not enabled.
  std::function<void(const SensorsConfig& enabled, SensorWiring& run)> attach;
};

// Every sensor by name, in the order run.json lists them. The list is in SensorRegistry.cpp.
class SensorRegistry : public config::NamedRegistry<SensorEntry> {
 public:
  SensorRegistry() : NamedRegistry("sensor") {}
  static const SensorRegistry& instance();

  // The sensor whose readings become messages of `kind` for pipelines, or null.
  const SensorEntry* emitterOf(core::MessageKind kind) const;
  // The message kinds the scenario's enabled sensors hand the SLAM side.
  core::MessageKinds pipelineInputs(const SensorsConfig& sensors) const;
  // Every sensor as faults see it in a scenario with `sensors`.
  std::vector<FaultTarget> faultTargets(const SensorsConfig& sensors) const;
};

// Reads one sensor's keys: Config's fields(), then its validate() (checks across keys and the
// physics rate), then rejects keys nobody asked for. `enabled` must have been asked already.
template <class Config>
Config readSensorConfig(const config::ConfigNode& node, double physics_rate) {
  Config value;
  config::readFields(node, value);
  value.validate(node, physics_rate);
  node.done();
  return value;
}

// The entry of a sensor whose Config lists its keys in fields(), stored in SensorsConfig under
// `name`; `attach(config, run)` builds it and registers its observer.
template <class Config>
SensorEntry makeSensorEntry(std::string name, int lockstep_rank,
                            std::function<void(const Config&, SensorWiring&)> attach) {
  SensorEntry entry;
  entry.name = name;
  entry.lockstep_rank = lockstep_rank;
  entry.enabled = [name](const SensorsConfig& sensors) { return sensors.enabled(name); };
  entry.attach = [name, attach](const SensorsConfig& enabled, SensorWiring& run) {
    if (const Config* config = enabled.find<Config>(name)) attach(*config, run);
  };
  entry.read = [name](const config::ConfigNode& section, const SensorReadContext& context,
                      SensorsConfig& out) {
    const config::ConfigNode node = section.child(name);
    const bool enabled = node.getBool("enabled", true);
    const Config value = readSensorConfig<Config>(node, context.physics_rate);
    if (enabled) out.enable(name, value);
  };
  entry.echo = [name](const SensorsConfig& enabled) -> std::optional<nlohmann::ordered_json> {
    const Config* config = enabled.find<Config>(name);
    if (config == nullptr) return std::nullopt;
    return config::echoFields(*config);
  };
  return entry;
}

}  // namespace slamsim::harness
