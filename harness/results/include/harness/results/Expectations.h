#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/ConfigFields.h"
#include "harness/results/RunResult.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::harness {

// What a run must have for an expectation to be scored on it.
enum class ExpectationNeeds {
  kRoute,         // a route to follow (not drive commands alone)
  kSlam,          // a SLAM pipeline
  kOccupancyMap,  // a pipeline that makes an occupancy map, in a world with a floor plan
  kSlam3d,        // a pipeline that estimates in 3D
};

enum class Comparison { kAtMost, kAtLeast, kEquals };

// One expectation of `expect:`: its key, the thresholds it accepts, what it needs, the run's
// figure it is checked on and how. Reading, echoing, checking it applies and evaluating it all
// come from this row.
struct ExpectationRow {
  const char* key;
  bool boolean;  // true | false, compared as 1 | 0; otherwise a number in `range`
  config::Range range;
  ExpectationNeeds needs;
  Comparison comparison;
  // The run's figure; none when the run produced no such figure.
  std::optional<double> (*figure)(const RunResult& run);
  // A missing figure fails the expectation (a map that could not be scored); otherwise the
  // expectation is left out of the results.
  bool missing_fails;
};

// Every expectation, in the order run.json echoes them and metrics.json reports them.
const std::vector<ExpectationRow>& expectationTable();

// A scenario's `expect:` section: the thresholds it sets, in table order.
class ExpectConfig {
 public:
  // Reads and validates `expect:` (unknown keys and bad values are errors naming the key).
  static ExpectConfig read(const config::ConfigNode& node);

  // The threshold of `key` (1 or 0 for a boolean), when the scenario sets it.
  std::optional<double> threshold(const std::string& key) const;
  // The first key set among those that need `needs`, or none.
  std::optional<std::string> firstNeeding(ExpectationNeeds needs) const;
  bool empty() const { return set_.empty(); }
  // run.json's echo: {key: threshold}; reading it back gives the same section.
  nlohmann::ordered_json toJson() const;
  // Each expectation checked against a finished run's figures, in table order.
  std::vector<ExpectationResult> evaluate(const RunResult& run) const;

 private:
  std::vector<std::pair<const ExpectationRow*, double>> set_;
};

}  // namespace slamsim::harness
