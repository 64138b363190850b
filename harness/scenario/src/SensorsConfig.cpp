#include "harness/scenario/SensorsConfig.h"

#include "config/ConfigFields.h"
#include "harness/scenario/SensorRegistry.h"

namespace slamsim::harness {

nlohmann::ordered_json SensorsConfig::toJson() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const SensorEntry& entry : SensorRegistry::instance().entries()) {
    if (const auto echo = entry.echo(*this)) j[entry.name] = *echo;
  }
  config::FieldEcho(j).choice("raycaster", raycaster, sensors::rayCasterBackendNames());
  return j;
}

}  // namespace slamsim::harness
