#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace slamsim::harness {

// A run's metrics.json as flat named numbers: `slam.map.iou` -> 0.97. Booleans count as 0/1;
// the wall-clock `timing` object and the per-expectation list are left out (they are not
// deterministic, or repeat other entries). Order is the file's.
std::vector<std::pair<std::string, double>> flattenMetrics(const nlohmann::ordered_json& metrics);

// Whether a scenario run can report `path`: every figure metrics.json has for a SLAM run with a
// floor plan and loop closures, plus any pipeline counter (`slam.pipeline.*`) and any fault
// window (`faults.*`), whose names depend on the scenario.
bool isKnownMetric(const std::string& path);
// Known metric paths, sorted, for "expected one of" messages.
std::vector<std::string> knownMetrics();

// The unit of a metric from its name's suffix (`_m` metres, `_rad` radians, `_s` seconds,
// `rpe_per_m` m/m); empty for ratios and counts.
std::string metricUnit(const std::string& path);

}  // namespace slamsim::harness
