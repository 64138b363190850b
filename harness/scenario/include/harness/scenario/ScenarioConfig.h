#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "harness/faults/FaultPlan.h"
#include "harness/results/Expectations.h"
#include "harness/scenario/ObstaclesConfig.h"
#include "harness/scenario/SensorsConfig.h"
#include "sim/ResourceLocator.h"
#include "sim/RouteFollower.h"
#include "sim/Scene.h"
#include "sim/TwistSchedule.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::harness {

// The scenario's SLAM pipeline, resolved once from `slam.pipeline`: its registry entry and its
// settings (the pipeline's own keys of `slam:`, read by the entry).
struct SlamChoice {
  const core::PipelineEntry* entry = nullptr;
  std::shared_ptr<const core::PipelineSettings> settings;

  const std::string& name() const { return entry->name; }
};

// The validated, fully defaulted content of a scenario file after `--set` overrides.
struct ScenarioConfig {
  std::string source;  // path of the scenario file
  std::string name;
  std::string description;
  std::string world;
  std::string world_xml;  // resolved path
  std::string robot;
  std::string robot_yaml;      // resolved path
  std::string floorplan_yaml;  // the world's ground-truth floor plan (may be missing)
  std::uint64_t seed = 0;
  double duration = 0.0;
  sim::PhysicsSettings physics;
  core::Pose2 start;
  sim::RouteSpec route;  // no waypoints in a scenario driven by commands alone
  // `drive.commands`: body twists held from their times, as a hand-driven session recorded
  // them; with a route too, the route is followed until the first command.
  std::vector<sim::TimedTwist> drive;
  double control_rate = 100.0;
  double ground_truth_rate = 50.0;
  SensorsConfig sensors;
  ObstaclesConfig obstacles;       // people and carts walking their paths (`obstacles:`)
  std::optional<SlamChoice> slam;  // empty when no pipeline runs
  FaultPlan faults;                // empty without a `faults:` section
  ExpectConfig expect;

  nlohmann::ordered_json toJson() const;
};

// Largest `seed` a scenario accepts (integers up to it are exact as doubles).
constexpr double kMaxScenarioSeed = 9.0e15;

// Pipeline names `slam.pipeline` accepts: "none" and the registry's (sensor names are
// SensorRegistry::names()).
const std::vector<std::string>& knownPipelineNames();

// Loads and validates a scenario file. Throws config::ConfigError naming file, line and key.
ScenarioConfig loadScenario(const std::string& path, const std::vector<std::string>& overrides,
                            const sim::ResourceLocator& resources);
// The same from a parsed tree (`source` names it in run.json), e.g. from text in memory.
ScenarioConfig loadScenario(const config::ConfigNode& root, const std::string& source,
                            const sim::ResourceLocator& resources);

}  // namespace slamsim::harness
