#include "harness/scenario/ObstaclesConfig.h"

#include <algorithm>

#include "config/ConfigFields.h"
#include "config/ConfigNode.h"
#include "sim/ResourceLocator.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;

// The key under which `obstacles:` takes the world's own; every other key names an obstacle.
constexpr char kWorldKey[] = "world";

// One entry over `base` (a world obstacle of that name), or from scratch when there is none:
// then its kind and its waypoints must be given. The caller calls node.done().
sim::MovingObstacle readObstacle(const ConfigNode& node, const std::string& name,
                                 const sim::MovingObstacle* base) {
  sim::MovingObstacle obstacle = base != nullptr ? *base : sim::MovingObstacle{};
  obstacle.name = name;
  if (base == nullptr) {
    for (const char* key : {"kind", "waypoints"}) {
      if (!node.has(key)) node.fail(key, "missing required key");
    }
  }
  config::readFields(node, obstacle);
  if (obstacle.kind != sim::ObstacleKind::kCart && node.has("size")) {
    node.fail("size", "only a cart has a size (a person is 0.5 m wide and 1.7 m tall)");
  }
  const std::string problem = sim::pathProblem(obstacle);
  if (!problem.empty()) node.fail(node.has("waypoints") ? "waypoints" : "mode", problem);
  return obstacle;
}

// The section's entry for an obstacle named `name`, once the name is one MJCF can take.
ConfigNode obstacleNode(const ConfigNode& section, const std::string& name) {
  if (!sim::validObstacleName(name)) {
    section.fail(name, "an obstacle's name may hold only letters, digits, '_' and '-'");
  }
  return section.child(name);
}

// worlds/<name>/obstacles.yaml: `obstacles:`, entries as in a scenario (no `world`, no
// `enabled`).
std::vector<sim::MovingObstacle> readWorldObstacles(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path, {});
  const ConfigNode section = root.requireChild("obstacles");
  std::vector<sim::MovingObstacle> out;
  for (const std::string& name : section.keys()) {
    const ConfigNode node = obstacleNode(section, name);
    out.push_back(readObstacle(node, name, nullptr));
    node.done();
  }
  section.done();
  root.done();
  return out;
}

}  // namespace

nlohmann::ordered_json ObstaclesConfig::toJson() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j[kWorldKey] = world;
  // The active ones in run order, then the disabled ones: read back, the world's come first in
  // its file's order whatever the echo's, so the run order is kept.
  std::vector<std::pair<const sim::MovingObstacle*, bool>> all;
  for (const auto& o : active) all.emplace_back(&o, true);
  for (const auto& o : disabled) all.emplace_back(&o, false);
  for (const auto& [o, enabled] : all) {
    nlohmann::ordered_json entry = nlohmann::ordered_json::object();
    if (!enabled) entry["enabled"] = false;
    entry.update(config::echoFields(*o));
    j[o->name] = entry;
  }
  return j;
}

ObstaclesConfig readObstacles(const ConfigNode& section, const std::string& world_obstacles_yaml) {
  ObstaclesConfig config;
  config.world = section.getBool(kWorldKey, true);
  config.world_declares = sim::fileExists(world_obstacles_yaml);
  std::vector<sim::MovingObstacle> world;
  if (config.world && config.world_declares) world = readWorldObstacles(world_obstacles_yaml);
  std::vector<std::pair<sim::MovingObstacle, bool>> all;  // obstacle, enabled
  for (sim::MovingObstacle& o : world) all.emplace_back(std::move(o), true);
  for (const std::string& name : section.keys()) {
    if (name == kWorldKey) continue;
    auto it = std::find_if(all.begin(), all.end(),
                           [&](const auto& entry) { return entry.first.name == name; });
    const sim::MovingObstacle* base = it != all.end() ? &it->first : nullptr;
    const ConfigNode node = obstacleNode(section, name);
    sim::MovingObstacle obstacle = readObstacle(node, name, base);
    const bool enabled = node.getBool("enabled", true);
    node.done();
    if (it != all.end()) {
      *it = {std::move(obstacle), enabled};
    } else {
      all.emplace_back(std::move(obstacle), enabled);
    }
  }
  section.done();
  for (auto& [o, enabled] : all) (enabled ? config.active : config.disabled).push_back(o);
  return config;
}

}  // namespace slamsim::harness
