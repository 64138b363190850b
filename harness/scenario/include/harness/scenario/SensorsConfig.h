#pragma once

#include <any>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "sensors_sim/RayCaster.h"

namespace slamsim::harness {

// The enabled sensors of `sensors:`, each stored under its registry name with the config type
// its SensorRegistry entry reads and echoes (harness/scenario/SensorRegistry.h), so a new sensor
// adds nothing here; and the keys of `sensors:` that belong to no one sensor.
class SensorsConfig {
 public:
  // The config of the enabled sensor `name`, or null when the scenario does not enable it.
  template <class Config>
  const Config* find(const std::string& name) const {
    const auto it = enabled_.find(name);
    if (it == enabled_.end()) return nullptr;
    if (it->second.type() != typeid(Config)) {
      throw std::logic_error("sensor " + name + " is stored with another config type");
    }
    return std::any_cast<Config>(&it->second);
  }
  template <class Config>
  void enable(const std::string& name, Config config) {
    enabled_[name] = std::move(config);
  }
  bool enabled(const std::string& name) const { return enabled_.count(name) > 0; }

  std::string survey_yaml;  // the world's survey.yaml, when a total station is enabled
  // `sensors.raycaster`: how the lidars and the total station cast rays (same distances).
  sensors::RayCasterBackend raycaster = sensors::RayCasterBackend::kEmbree;

  // Every enabled sensor's echo, in registry order.
  nlohmann::ordered_json toJson() const;

 private:
  std::map<std::string, std::any> enabled_;
};

}  // namespace slamsim::harness
