#include "harness/scenario/ScenarioConfig.h"

#include <cmath>

#include "config/ConfigFields.h"
#include "config/ConfigNode.h"
#include "harness/scenario/DriveSection.h"
#include "harness/scenario/RouteSection.h"
#include "harness/scenario/SensorRegistry.h"
#include "sim/StartPoseCheck.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;
using config::Range;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

void readPhysics(const ConfigNode& node, sim::PhysicsSettings& physics) {
  config::readFields(node, physics);
  node.done();
}

// `route:`, read into the scenario's route and control rate.
void readRoute(const ConfigNode& node, ScenarioConfig& config) {
  RouteSection route;
  route.max_control_rate = 1.0 / config.physics.dt;
  config::readFields(node, route);
  route.validate(node);
  node.done();
  config.route = route.spec;
  config.control_rate = route.control_rate;
}

// `drive:`, a scenario driven by recorded commands instead of a route, or after one.
void readDrive(const ConfigNode& node, ScenarioConfig& config) {
  DriveSection drive;
  drive.control_rate = config.control_rate;
  drive.after_route = !config.route.waypoints.empty();
  drive.max_control_rate = 1.0 / config.physics.dt;
  config::readFields(node, drive);
  drive.validate(node, config.duration);
  node.done();
  config.drive = drive.commands;
  config.control_rate = drive.control_rate;
}

void readSensors(const ConfigNode& node, ScenarioConfig& config,
                 const sim::ResourceLocator& resources) {
  const SensorRegistry& registry = SensorRegistry::instance();
  const SensorReadContext context{1.0 / config.physics.dt, config.world,
                                  resources.worldDir(config.world)};
  for (const std::string& name : node.keys()) {
    if (name == "raycaster") continue;
    if (!registry.has(name)) {
      node.fail(name, "unknown sensor (expected one of: " + joined(registry.names()) + ")");
    }
    registry.find(name).read(node, context, config.sensors);
  }
  config::FieldReader(node).choice("raycaster", config.sensors.raycaster,
                                   sensors::rayCasterBackendNames());
  node.done();
}

// The messages a pipeline cannot work without must come from an enabled sensor that hands them
// to pipelines.
void checkPipelineInputs(const ConfigNode& slam, const SlamChoice& choice,
                         const SensorsConfig& sensors) {
  const SensorRegistry& registry = SensorRegistry::instance();
  const core::MessageKinds offered = registry.pipelineInputs(sensors);
  for (core::MessageKind kind : choice.entry->inputs.required.list()) {
    if (offered.contains(kind)) continue;
    const SensorEntry* sensor = registry.emitterOf(kind);
    slam.fail("pipeline", choice.name() + " needs " +
                              (sensor ? "sensors." + sensor->name
                                      : std::string(core::messageKindDescription(kind)) +
                                            ", which no sensor gives pipelines"));
  }
}

// An expectation the run can never be scored on would pass by being left out: route scores need
// a route, SLAM scores a pipeline, 3D scores a 3D pipeline, occupancy-map scores a pipeline that
// makes an occupancy map in a world with a floor plan.
void checkExpectationsApply(const ConfigNode& root, const ConfigNode& expect,
                            const ScenarioConfig& config) {
  using N = ExpectationNeeds;
  const ExpectConfig& e = config.expect;
  if (config.route.waypoints.empty()) {
    if (const auto key = e.firstNeeding(N::kRoute)) {
      expect.fail(*key, "needs a route; this scenario is driven by drive.commands");
    }
  }
  const bool slam_expected =
      e.firstNeeding(N::kSlam) || e.firstNeeding(N::kOccupancyMap) || e.firstNeeding(N::kSlam3d);
  if (slam_expected && !config.slam) {
    root.fail("expect", "SLAM expectations (ate_*, error_rate_max, map_*) need a slam.pipeline");
  }
  if (!config.slam) return;
  const bool in_3d = config.slam->entry->inputs.in3d();
  if (const auto key = e.firstNeeding(N::kSlam3d); key && !in_3d) {
    expect.fail(*key, config.slam->name() + " estimates in 2D; this scores a 3D pipeline");
  }
  if (const auto key = e.firstNeeding(N::kOccupancyMap); key && in_3d) {
    expect.fail(*key,
                config.slam->name() +
                    " makes a 3D map (map.pcd), not an occupancy map; see map_cloud_mean_max");
  }
}

// Occupancy-map scores compare against the world's floor plan, which must exist.
void checkFloorPlanExists(const ConfigNode& expect, const ScenarioConfig& config) {
  const auto key = config.expect.firstNeeding(ExpectationNeeds::kOccupancyMap);
  if (key && !sim::fileExists(config.floorplan_yaml)) {
    expect.fail(*key, "world '" + config.world + "' has no floorplan.yaml");
  }
}

// `slam:`: the pipeline by name, resolved into its entry and its settings; none without one.
std::optional<SlamChoice> readSlam(const ConfigNode& slam) {
  const std::string name = slam.getString("pipeline", "none", knownPipelineNames());
  std::optional<SlamChoice> choice;
  if (name != "none") {
    const core::PipelineEntry& entry = core::PipelineRegistry::instance().find(name);
    choice = SlamChoice{&entry, entry.read(slam)};
  }
  slam.done();
  return choice;
}

}  // namespace

const std::vector<std::string>& knownPipelineNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = {"none"};
    for (const std::string& n : core::PipelineRegistry::instance().names()) all.push_back(n);
    return all;
  }();
  return names;
}

ScenarioConfig loadScenario(const std::string& path, const std::vector<std::string>& overrides,
                            const sim::ResourceLocator& resources) {
  return loadScenario(ConfigNode::loadFile(path, overrides), path, resources);
}

ScenarioConfig loadScenario(const ConfigNode& root, const std::string& source,
                            const sim::ResourceLocator& resources) {
  ScenarioConfig config;
  config.source = source;
  config.name = root.requireString("name");
  config.description = root.getString("description", "");
  config.world = root.requireString("world");
  config.world_xml = resources.worldXml(config.world);
  if (!sim::fileExists(config.world_xml)) {
    root.fail("world", "unknown world '" + config.world +
                           "' (available: " + joined(resources.worlds()) + ")");
  }
  config.robot = root.getString("robot", "mecanum");
  config.robot_yaml = resources.robotYaml(config.robot);
  if (!sim::fileExists(config.robot_yaml)) {
    root.fail("robot", "unknown robot '" + config.robot +
                           "' (available: " + joined(resources.robots()) + ")");
  }
  config.seed = static_cast<std::uint64_t>(root.getInt("seed", 0, {0.0, kMaxScenarioSeed}));
  config.duration = root.requireDouble("duration", {0.0, 86400.0, true, false});
  readPhysics(root.child("physics"), config.physics);

  const ConfigNode start = root.requireChild("start");
  config.start.x = start.requireDouble("x");
  config.start.y = start.requireDouble("y");
  config.start.yaw = start.getDouble("yaw", 0.0, Range::closed(-M_PI, M_PI));
  start.done();
  // Checked here, not when the run starts: a robot on an obstacle only shows once it is stuck.
  const std::string start_problem =
      sim::startPoseProblem(config.world_xml, resources.worldDir(config.world) + "/floorplan.yaml",
                            sim::RobotDescription::load(config.robot_yaml), config.start);
  if (!start_problem.empty()) start.fail("x", start_problem);

  // A route, drive commands, or both: the route is followed until the commands start.
  if (root.has("route") || !root.has("drive")) readRoute(root.requireChild("route"), config);
  if (root.has("drive")) readDrive(root.child("drive"), config);
  const ConfigNode gt = root.child("ground_truth");
  config.ground_truth_rate =
      gt.getDouble("rate", config.ground_truth_rate, {0.0, 1.0 / config.physics.dt, true, false});
  gt.done();
  readSensors(root.child("sensors"), config, resources);
  config.obstacles =
      readObstacles(root.child("obstacles"), resources.worldDir(config.world) + "/obstacles.yaml");
  config.faults = readFaultPlan(root.child("faults"), config.duration,
                                SensorRegistry::instance().faultTargets(config.sensors));
  const ConfigNode slam = root.child("slam");
  config.slam = readSlam(slam);
  const ConfigNode expect = root.child("expect");
  config.expect = ExpectConfig::read(expect);
  if (config.slam) checkPipelineInputs(slam, *config.slam, config.sensors);
  config.floorplan_yaml = resources.worldDir(config.world) + "/floorplan.yaml";
  checkExpectationsApply(root, expect, config);
  checkFloorPlanExists(expect, config);
  root.done();
  return config;
}

nlohmann::ordered_json ScenarioConfig::toJson() const {
  nlohmann::ordered_json j;
  j["name"] = name;
  if (!description.empty()) j["description"] = description;
  j["world"] = world;
  j["robot"] = robot;
  j["seed"] = seed;
  j["duration"] = duration;
  j["physics"] = config::echoFields(physics);
  j["start"] = {{"x", start.x}, {"y", start.y}, {"yaw", start.yaw}};
  if (!route.waypoints.empty()) {
    RouteSection section;
    section.spec = route;
    section.control_rate = control_rate;
    j["route"] = config::echoFields(section);
  }
  if (!drive.empty()) {
    DriveSection section;
    section.commands = drive;
    section.control_rate = control_rate;
    section.after_route = !route.waypoints.empty();
    j["drive"] = config::echoFields(section);
  }
  j["ground_truth"] = {{"rate", ground_truth_rate}};
  j["sensors"] = sensors.toJson();
  if (obstacles.echoed()) j["obstacles"] = obstacles.toJson();
  if (!faults.empty()) j["faults"] = faults.toJson();
  j["slam"] = {{"pipeline", slam ? slam->name() : "none"}};
  if (slam) j["slam"].update(slam->settings->echo());
  j["expect"] = expect.toJson();
  return j;
}

}  // namespace slamsim::harness
