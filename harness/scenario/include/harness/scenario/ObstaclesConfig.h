#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/MovingObstacle.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::harness {

// The moving obstacles of a run: the world's own (worlds/<name>/obstacles.yaml, when it exists)
// unless the scenario's `obstacles.world` is false, each changed key by key by a scenario entry
// of the same name (or left out with `enabled: false`), then the scenario's own.
struct ObstaclesConfig {
  bool world = true;                          // `obstacles.world`: take the world's obstacles
  bool world_declares = false;                // the world has an obstacles.yaml
  std::vector<sim::MovingObstacle> active;    // in the run: the world's in file order, then new
  std::vector<sim::MovingObstacle> disabled;  // `enabled: false`, still validated and echoed

  // Whether run.json shows the section: scenarios in worlds without obstacles that declare none
  // echo (and hash) as before.
  bool echoed() const { return world_declares || !active.empty() || !disabled.empty(); }
  // run.json's echo: {world, name: {[enabled: false,] kind, waypoints, ...}} in run order;
  // read back over the same world, it gives the same obstacles.
  nlohmann::ordered_json toJson() const;
};

// Reads `obstacles:` of a scenario over the world's `world_obstacles_yaml` (which need not
// exist). Throws config::ConfigError naming the file (the scenario's or the world's), the line
// and the key.
ObstaclesConfig readObstacles(const config::ConfigNode& section,
                              const std::string& world_obstacles_yaml);

}  // namespace slamsim::harness
