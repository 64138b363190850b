#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/ResourceLocator.h"
#include "sim/RouteFollower.h"
#include "sim/Scene.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::scenario {

// A sensor's section of `sensors:`. Issue-by-issue the sensors grow their own keys; until a
// sensor is implemented only these are accepted.
struct SensorConfig {
  bool enabled = true;
  double rate = 0.0;  // Hz
};

struct ExpectConfig {
  std::optional<double> route_end_error_max;  // m, final ground-truth position vs route goal
  std::optional<bool> route_complete;         // the follower reached the goal in time
};

// The validated, fully defaulted content of a scenario file after `--set` overrides.
struct ScenarioConfig {
  std::string source;  // path of the scenario file
  std::string name;
  std::string description;
  std::string world;
  std::string world_xml;  // resolved path
  std::string robot;
  std::string robot_yaml;  // resolved path
  std::uint64_t seed = 0;
  double duration = 0.0;
  sim::PhysicsSettings physics;
  core::Pose2 start;
  sim::RouteSpec route;
  std::string heading_name;  // as written, for run.json
  double control_rate = 100.0;
  double ground_truth_rate = 50.0;
  std::map<std::string, SensorConfig> sensors;
  std::string slam_pipeline = "none";
  ExpectConfig expect;

  nlohmann::ordered_json toJson() const;
};

// Sensor names the `sensors:` section accepts, and pipeline names `slam.pipeline` accepts.
const std::vector<std::string>& knownSensorNames();
const std::vector<std::string>& knownPipelineNames();

// Loads and validates a scenario file. Throws core::ConfigError naming file, line and key.
ScenarioConfig loadScenario(const std::string& path, const std::vector<std::string>& overrides,
                            const sim::ResourceLocator& resources);

}  // namespace slamsim::scenario
