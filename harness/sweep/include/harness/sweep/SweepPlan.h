#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/sweep/StudySpec.h"

namespace slamsim::harness {

// A varied parameter as the results see it: its key, unit, whether it is numeric, and the
// dimension (zip group) it belongs to.
struct SweepParameter {
  std::string key;
  std::string unit;
  bool numeric = false;
  size_t dimension = 0;

  std::string label() const { return unit.empty() ? key : key + " (" + unit + ")"; }
};

// One run of a sweep: the `slamsim run` it is, and where it sits in the study.
struct PlannedRun {
  std::string id;  // configHash of its effective scenario: the name of DIR/runs/<id>/
  size_t point = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  // every --set, the study's fixed ones first
};

// The expanded study: every parameter point (the product of the dimensions, the last varying
// fastest) times every seed, in a fixed order, with each run's identity. This is what
// DIR/sweep.json holds, so shards and --collect need nothing else.
struct SweepPlan {
  std::string name;
  std::string description;
  std::string source;      // study file or "command line"
  std::string study_text;  // for the report
  std::string scenario;
  std::vector<SweepParameter> parameters;
  std::vector<std::vector<std::string>> points;    // per point, the value text of each parameter
  std::vector<std::vector<double>> point_numbers;  // the same as numbers (NaN when not numeric)
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> metrics;
  bool metrics_listed = false;
  std::vector<std::pair<std::string, std::string>> metric_plots;  // (x metric, y metric)
  std::vector<PlannedRun> runs;

  nlohmann::ordered_json toJson() const;
  // Throws config::ConfigError naming `source` when the manifest is not one this binary wrote.
  static SweepPlan fromJson(const nlohmann::ordered_json& j, const std::string& source);
};

// Expands a study. Every run's effective scenario is loaded (so a combination of values the
// scenario rejects is an error before anything runs) and hashed for its id.
SweepPlan planSweep(const StudySpec& study, const sim::ResourceLocator& resources);

// The runs shard `index` of `count` owns: every count-th run from the index-th.
std::vector<const PlannedRun*> shardRuns(const SweepPlan& plan, int index, int count);

// 64-bit FNV-1a of the text, as 16 hex digits: stable across machines and builds.
std::string hashText(const std::string& text);

}  // namespace slamsim::harness
