#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/ResourceLocator.h"

namespace slamsim::harness {

// One value a varied key takes: the YAML text handed to the scenario as `--set key=text`, and
// its number when it is one (plot axes need it).
struct ParameterValue {
  std::string text;
  std::optional<double> number;
  std::string where;  // its place in the study file (or the --vary option), for messages
};

struct StudyParameter {
  std::string key;   // a scenario key path: sensors.lidar2d.noise.range_sigma, slam.pipeline
  std::string unit;  // of the values, for plot axes (may be empty)
  std::vector<ParameterValue> values;

  bool numeric() const;  // every value is a number
  // "key (unit)" or "key", for axes and tables.
  std::string label() const;
};

// Parameters that vary together (a `zip:` entry): value i of each goes into the same run. A
// plain parameter is a dimension of one.
struct StudyDimension {
  std::vector<StudyParameter> parameters;  // all of the same length
  size_t size() const { return parameters.front().values.size(); }
};

// A parameter study: a base scenario, the product of its dimensions, the seeds and the metrics
// to summarise. Validated on load; every run it names is a valid `slamsim run` of the scenario.
struct StudySpec {
  std::string source;  // the study file, or "command line" for a quick sweep
  std::string text;    // the study file as written, for the report
  std::string name;
  std::string description;
  std::string scenario;  // path of the base scenario file
  // `key=value` overrides applied to every run, before the varied ones (a study's `set:`).
  std::vector<std::string> fixed_overrides;
  std::vector<StudyDimension> dimensions;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> metrics;  // dotted paths into metrics.json
  bool metrics_listed = false;       // false: the default metrics, those a run reports
  // Extra plots of one metric's mean against another's (ATE against closures accepted).
  std::vector<std::pair<std::string, std::string>> metric_plots;  // (x, y)
};

// More runs than a study means: two long ranges multiplied by mistake.
constexpr size_t kMaxStudyRuns = 200000;

// Metrics summarised when a study lists none: the SLAM accuracy figures and the route error.
const std::vector<std::string>& defaultStudyMetrics();

// The study file for what the user typed: an existing path as it is, else a shipped study by
// name (`lidar_range_noise` -> scenarios/studies/lidar_range_noise.yaml).
std::string resolveStudyPath(const std::string& typed, const sim::ResourceLocator& resources);
// Whether the YAML file at `path` is a study (has `vary:`) rather than a scenario.
bool isStudyFile(const std::string& path);

// Reads and validates a study file. Throws config::ConfigError naming file, line and key:
// unknown keys, an empty or endless range, a step of 0, values of the wrong kind, and any value
// (or combination of values) the scenario itself rejects.
// `overrides` (the command line's --set) apply to every run after the study's own `set:`.
StudySpec loadStudy(const std::string& path, const sim::ResourceLocator& resources,
                    const std::vector<std::string>& overrides = {});

// `slamsim sweep SCENARIO --vary key=v1,v2 --vary key=start:stop:step --seeds N`: seeds 1..N.
StudySpec quickStudy(const std::string& scenario, const std::vector<std::string>& vary,
                     int seed_count, const sim::ResourceLocator& resources,
                     const std::vector<std::string>& overrides = {});

}  // namespace slamsim::harness
