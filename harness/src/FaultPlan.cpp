#include "harness/FaultPlan.h"

#include <sstream>
#include <utility>

#include "config/ConfigNode.h"
#include "harness/ScenarioConfig.h"

namespace slamsim::harness {
namespace {

const std::vector<std::pair<std::string, FaultType>>& typeNames() {
  static const std::vector<std::pair<std::string, FaultType>> names = {
      {"lidar_blackout", FaultType::kLidarBlackout},
      {"imu_spikes", FaultType::kImuSpikes},
      {"imu_saturation", FaultType::kImuSaturation},
      {"encoder_slip", FaultType::kEncoderSlip},
      {"encoder_stuck", FaultType::kEncoderStuck},
      {"total_station_outliers", FaultType::kTotalStationOutliers},
      {"total_station_occlusion", FaultType::kTotalStationOcclusion},
      {"delay", FaultType::kDelay},
      {"drop", FaultType::kDrop}};
  return names;
}

// The sensor a fault acts on, and whether the scenario enables it.
std::pair<const char*, bool> sensorOf(const Fault& fault, const SensorsConfig& sensors) {
  switch (fault.type) {
    case FaultType::kLidarBlackout:
      return fault.lidar == FaultLidar::kLidar2d
                 ? std::make_pair("lidar2d", sensors.lidar2d.has_value())
                 : std::make_pair("lidar3d", sensors.lidar3d.has_value());
    case FaultType::kImuSpikes:
    case FaultType::kImuSaturation:
      return {"imu", sensors.imu.has_value()};
    case FaultType::kEncoderSlip:
    case FaultType::kEncoderStuck:
      return {"encoders", sensors.encoders.has_value()};
    case FaultType::kTotalStationOutliers:
    case FaultType::kTotalStationOcclusion:
      return {"total_station", sensors.total_station.has_value()};
    case FaultType::kDelay:
    case FaultType::kDrop:
      break;
  }
  switch (fault.stream) {
    case FaultStream::kEncoders:
      return {"encoders", sensors.encoders.has_value()};
    case FaultStream::kImu:
      return {"imu", sensors.imu.has_value()};
    case FaultStream::kLidar2d:
      break;
  }
  return {"lidar2d", sensors.lidar2d.has_value()};
}

// Collects the keys a fault's fields() lists, to ask for those without a default.
struct KeyList {
  std::vector<std::string> keys;
  template <class T, class... Validation>
  void operator()(const char* key, const T&, const Validation&...) {
    keys.push_back(key);
  }
  template <class Enum>
  void choice(const char* key, const Enum&, const std::vector<std::pair<std::string, Enum>>&) {
    keys.push_back(key);
  }
};

// Keys every fault may leave out; all others must be written, since no default would be a
// meaningful fault (a saturation limit, a probability, a delay).
bool hasDefault(const std::string& key) {
  return key == "settle" || key == "sensor" || key == "wheel" || key == "jitter";
}

Fault readFault(const config::ConfigNode& node, const std::string& name, double duration,
                const SensorsConfig& sensors) {
  Fault fault;
  fault.name = name;
  std::vector<std::string> allowed;
  for (const auto& [type_name, type] : typeNames()) allowed.push_back(type_name);
  const std::string type = node.requireString("type", allowed);
  for (const auto& [type_name, value] : typeNames()) {
    if (type_name == type) fault.type = value;
  }
  KeyList listed;
  fault.fields(listed);
  for (const std::string& key : listed.keys) {
    if (!hasDefault(key) && !node.has(key)) node.fail(key, "missing required key for " + type);
  }
  config::readFields(node, fault);
  node.done();
  if (fault.end <= fault.start) node.fail("end", "must be after start");
  if (fault.end > duration) {
    std::ostringstream text;
    text << "is after the run ends (duration " << duration << " s)";
    node.fail("end", text.str());
  }
  const auto [sensor, enabled] = sensorOf(fault, sensors);
  if (!enabled) {
    node.fail("type", type + " acts on sensors." + sensor + ", which is not enabled");
  }
  return fault;
}

}  // namespace

const char* Fault::typeName() const {
  for (const auto& [name, value] : typeNames()) {
    if (value == type) return name.c_str();
  }
  return "unknown";
}

bool FaultPlan::hasTransportFaults() const {
  for (const Fault& f : faults) {
    if (f.isTransport()) return true;
  }
  return false;
}

nlohmann::ordered_json FaultPlan::toJson() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Fault& f : faults) {
    nlohmann::ordered_json entry;
    entry["type"] = f.typeName();
    entry.update(config::echoFields(f));
    j[f.name] = entry;
  }
  return j;
}

FaultPlan readFaultPlan(const config::ConfigNode& section, double duration,
                        const SensorsConfig& sensors) {
  FaultPlan plan;
  for (const std::string& name : section.keys()) {
    plan.faults.push_back(readFault(section.child(name), name, duration, sensors));
  }
  section.done();
  return plan;
}

}  // namespace slamsim::harness
