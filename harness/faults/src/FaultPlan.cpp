#include "harness/faults/FaultPlan.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "config/ConfigNode.h"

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
      {"drop", FaultType::kDrop},
      {"odometry_stall", FaultType::kOdometryStall},
      {"odometry_spike", FaultType::kOdometrySpike}};
  return names;
}

// The sensors `fault` may act on: those that take its type, or for a transport fault those
// that send the SLAM side messages.
std::vector<const FaultTarget*> candidates(const Fault& fault,
                                           const std::vector<FaultTarget>& targets) {
  std::vector<const FaultTarget*> out;
  for (const FaultTarget& t : targets) {
    const bool takes = fault.isTransport() ? t.stream.has_value()
                                           : std::find(t.faults.begin(), t.faults.end(),
                                                       fault.type) != t.faults.end();
    if (takes) out.push_back(&t);
  }
  return out;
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

// Keys a fault may leave out; all others must be written, since no default would be a
// meaningful fault (a saturation limit, a probability, a delay). A transport fault's stream is
// any stream, so it must be named; an odometry fault's is the odometry, which one sensor sends.
bool hasDefault(const Fault& fault, const std::string& key) {
  if (key == "stream") return !fault.isTransport();
  return key == "settle" || key == "sensor" || key == "wheel" || key == "jitter";
}

Fault readFault(const config::ConfigNode& node, const std::string& name, double duration,
                const std::vector<FaultTarget>& targets) {
  Fault fault;
  fault.name = name;
  std::vector<std::string> allowed;
  for (const auto& [type_name, type] : typeNames()) allowed.push_back(type_name);
  const std::string type = node.requireString("type", allowed);
  for (const auto& [type_name, value] : typeNames()) {
    if (type_name == type) fault.type = value;
  }
  const std::vector<const FaultTarget*> options = candidates(fault, targets);
  for (const FaultTarget* t : options) fault.sensor_choices.push_back(t->sensor);
  if (!options.empty()) fault.sensor = options.front()->sensor;  // the default where one may choose
  KeyList listed;
  fault.fields(listed);
  for (const std::string& key : listed.keys) {
    if (!hasDefault(fault, key) && !node.has(key)) {
      node.fail(key, "missing required key for " + type);
    }
  }
  config::readFields(node, fault);
  node.done();
  if (fault.end <= fault.start) node.fail("end", "must be after start");
  if (fault.end > duration) {
    std::ostringstream text;
    text << "is after the run ends (duration " << duration << " s)";
    node.fail("end", text.str());
  }
  const FaultTarget* target = nullptr;
  for (const FaultTarget* t : options) {
    if (t->sensor == fault.sensor) target = t;
  }
  if (target == nullptr) node.fail("type", type + " acts on no sensor of this scenario");
  if (!target->enabled) {
    node.fail("type", type + " acts on sensors." + fault.sensor + ", which is not enabled");
  }
  if (target->stream) fault.stream = *target->stream;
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
                        const std::vector<FaultTarget>& targets) {
  FaultPlan plan;
  for (const std::string& name : section.keys()) {
    plan.faults.push_back(readFault(section.child(name), name, duration, targets));
  }
  section.done();
  return plan;
}

}  // namespace slamsim::harness
