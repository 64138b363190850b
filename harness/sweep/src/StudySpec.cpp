#include "harness/sweep/StudySpec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "config/ConfigNode.h"
#include "harness/run/RunMetrics.h"
#include "harness/scenario/ScenarioConfig.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace fs = std::filesystem;
using config::ConfigError;
using config::ConfigNode;
using config::ConfigValue;
using config::Range;

namespace {

// More points than any study means: a range whose step was meant in other units.
constexpr size_t kMaxValuesPerParameter = 100000;

std::optional<double> asNumber(const std::string& text) {
  try {
    const YAML::Node node = YAML::Load(text);
    if (!node.IsScalar()) return std::nullopt;
    const double v = node.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::string formatRangeValue(double v, bool integral) {
  char buf[40];
  if (integral) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.12g", v);  // 0.1 + 2 * 0.05 prints as 0.2
  }
  return buf;
}

bool writtenAsInteger(const ConfigNode& node, const std::string& key) {
  const std::string text = node.requireValue(key).text;
  return text.find_first_of(".eE") == std::string::npos;
}

// start + i * step for every i that stays within [start, stop] (stop included when a step
// lands on it, within rounding).
std::vector<ParameterValue> readRange(const ConfigNode& range) {
  const double start = range.requireDouble("start");
  const double stop = range.requireDouble("stop");
  const double step = range.requireDouble("step");
  range.done();
  if (step == 0.0) range.fail("step", "must not be 0");
  const double intervals = (stop - start) / step;
  if (intervals < -1e-9) {
    range.fail("step", "the range is empty: stepping from " + formatRangeValue(start, false) +
                           " by " + formatRangeValue(step, false) + " never reaches " +
                           formatRangeValue(stop, false));
  }
  const double count = std::floor(intervals + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxValuesPerParameter)) {
    range.fail("step", "gives " + formatRangeValue(count, true) + " values (at most " +
                           std::to_string(kMaxValuesPerParameter) + ")");
  }
  const bool integral = writtenAsInteger(range, "start") && writtenAsInteger(range, "step");
  const std::string where = range.requireValue("start").where;
  std::vector<ParameterValue> values;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    double v = start + i * step;
    if (std::abs(v) < 1e-9 * std::abs(step)) v = 0.0;  // 0.3 - 3 * 0.1 is 0, not -5.6e-17
    values.push_back({formatRangeValue(v, integral), v, where});
  }
  return values;
}

void checkKeyPath(const ConfigNode& node, const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' ||
      key.find("..") != std::string::npos || key.find_first_of(" =\t") != std::string::npos) {
    node.fail("key", "'" + key + "' is not a key path (like sensors.lidar2d.noise.range_sigma)");
  }
  if (key == "seed") node.fail("key", "seeds are varied by `seeds:`, not as a parameter");
}

StudyParameter readParameter(const ConfigNode& node) {
  StudyParameter p;
  p.key = node.requireString("key");
  checkKeyPath(node, p.key);
  p.unit = node.getString("unit", "");
  const bool has_values = node.has("values");
  const bool has_range = node.has("range");
  if (has_values == has_range) node.fail("key", "give either values: [...] or range: {...}");
  if (has_values) {
    for (const ConfigValue& v : node.requireValueList("values")) {
      p.values.push_back({v.text, v.scalar ? asNumber(v.text) : std::nullopt, v.where});
    }
  } else {
    p.values = readRange(node.requireChild("range"));
  }
  node.done();
  return p;
}

StudyDimension readDimension(const ConfigNode& node) {
  StudyDimension d;
  if (!node.has("zip")) {
    d.parameters.push_back(readParameter(node));
    return d;
  }
  for (const ConfigNode& item : node.requireSectionList("zip")) {
    d.parameters.push_back(readParameter(item));
    if (d.parameters.back().values.size() != d.parameters.front().values.size()) {
      item.fail("key", "zipped parameters need as many values each: " + d.parameters.front().key +
                           " has " + std::to_string(d.parameters.front().values.size()) + ", " +
                           d.parameters.back().key + " has " +
                           std::to_string(d.parameters.back().values.size()));
    }
  }
  node.done();
  return d;
}

std::vector<std::uint64_t> readSeeds(const ConfigNode& root) {
  std::vector<std::uint64_t> seeds;
  if (!root.requireValue("seeds").list) {
    // {first: 1, count: 10}
    const ConfigNode range = root.requireChild("seeds");
    const long long first = range.getInt("first", 1, Range::closed(0, kMaxScenarioSeed));
    const long long count = range.requireInt("count", Range::closed(1, 100000));
    range.done();
    if (first + count - 1 > kMaxScenarioSeed) {
      range.fail("count", "the last seed would exceed the scenario's largest seed 9e15");
    }
    for (long long i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first + i));
    return seeds;
  }
  const std::vector<ConfigValue> listed = root.requireValueList("seeds");
  std::set<std::uint64_t> seen;
  for (const ConfigValue& v : listed) {
    const std::optional<double> n = v.scalar ? asNumber(v.text) : std::nullopt;
    if (!n || *n < 0 || *n != std::floor(*n) || *n > kMaxScenarioSeed) {
      v.fail("expected a non-negative integer seed, got '" + v.text + "'");
    }
    const auto seed = static_cast<std::uint64_t>(*n);
    if (!seen.insert(seed).second) v.fail("seed " + v.text + " is listed twice");
    seeds.push_back(seed);
  }
  return seeds;
}

std::string unknownMetric(const std::string& name) {
  std::string list;
  for (const std::string& m : knownMetrics()) list += (list.empty() ? "" : ", ") + m;
  return "unknown metric '" + name + "' (metrics.json has: " + list +
         ", slam.pipeline.*, sensors.*, faults.*)";
}

void checkMetricName(const ConfigNode& node, const std::string& key, const std::string& name) {
  if (!isKnownMetric(name)) node.fail(key, unknownMetric(name));
}

// `plots: [{x: slam.loop_closures.accepted, y: slam.ate_rmse_m}]`
std::vector<std::pair<std::string, std::string>> readMetricPlots(const ConfigNode& root) {
  std::vector<std::pair<std::string, std::string>> plots;
  for (const ConfigNode& item : root.requireSectionList("plots")) {
    const std::string x = item.requireString("x");
    const std::string y = item.requireString("y");
    checkMetricName(item, "x", x);
    checkMetricName(item, "y", y);
    item.done();
    plots.emplace_back(x, y);
  }
  return plots;
}

std::vector<std::string> readMetrics(const ConfigNode& root) {
  std::vector<std::string> metrics;
  for (const ConfigValue& v : root.requireValueList("metrics")) {
    if (!v.scalar) v.fail("expected a metric name like slam.ate_rmse_m");
    if (!isKnownMetric(v.text)) v.fail(unknownMetric(v.text));
    metrics.push_back(v.text);
  }
  return metrics;
}

// Each value on top of the fixed overrides and the first value of every other dimension (a
// loop-closure setting needs the graph pipeline beside it), so a value the scenario rejects is
// reported at its own place in the study file. planSweep then checks every combination.
void checkValuesAgainstScenario(const StudySpec& study, const sim::ResourceLocator& resources) {
  for (size_t d = 0; d < study.dimensions.size(); ++d) {
    for (size_t i = 0; i < study.dimensions[d].size(); ++i) {
      std::vector<std::string> overrides = study.fixed_overrides;
      for (size_t other = 0; other < study.dimensions.size(); ++other) {
        for (const StudyParameter& p : study.dimensions[other].parameters) {
          overrides.push_back(p.key + "=" + p.values[other == d ? i : 0].text);
        }
      }
      try {
        loadScenario(study.scenario, overrides, resources);
      } catch (const ConfigError& e) {
        // Blame the value whose --set the message names, else this dimension's.
        const std::string message = e.what();
        const StudyParameter* blamed = &study.dimensions[d].parameters.front();
        size_t index = i;
        for (size_t other = 0; other < study.dimensions.size(); ++other) {
          for (const StudyParameter& p : study.dimensions[other].parameters) {
            if (message.find("--set " + p.key + "=") != std::string::npos) {
              blamed = &p;
              index = other == d ? i : 0;
            }
          }
        }
        const ParameterValue& v = blamed->values[index];
        throw ConfigError(v.where + ": " + blamed->key + ": the scenario rejects the value '" +
                          v.text + "': " + message);
      }
    }
  }
}

// Checked before any value is tried against the scenario: two long ranges multiplied would
// otherwise take hours to validate and plan.
void checkRunCount(const StudySpec& study, const std::string& where) {
  double runs = static_cast<double>(study.seeds.size());
  for (const StudyDimension& d : study.dimensions) runs *= static_cast<double>(d.size());
  if (runs > static_cast<double>(kMaxStudyRuns)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.3g", runs);
    throw ConfigError(where + ": the study has more than " + std::to_string(kMaxStudyRuns) +
                      " runs (" + count + " values x seeds); split it or use coarser ranges");
  }
}

// Whether one key path is the other or lies inside it (`slam` and `slam.pipeline`).
bool overlaps(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  return longer.compare(0, shorter.size(), shorter) == 0 &&
         (longer.size() == shorter.size() || longer[shorter.size()] == '.');
}

// Whether `key` is `outer` or lies inside it.
bool inside(const std::string& key, const std::string& outer) {
  return key.compare(0, outer.size(), outer) == 0 &&
         (key.size() == outer.size() || key[outer.size()] == '.');
}

// Every key varies in one place only, and no fixed override sets a varied key or a key inside
// a varied section: the varied value, applied after it, would replace it without a word. (A
// fixed section with a varied key inside it is fine: the section gives the rest.)
void checkDistinctKeys(const StudySpec& study) {
  std::vector<const StudyParameter*> seen;
  for (const StudyDimension& d : study.dimensions) {
    for (const StudyParameter& p : d.parameters) {
      for (const StudyParameter* q : seen) {
        if (overlaps(p.key, q->key)) {
          throw ConfigError(p.values.front().where + ": " + p.key + ": varied twice (" +
                            (p.key == q->key ? "listed again" : "overlaps " + q->key) + ")");
        }
      }
      seen.push_back(&p);
      for (const std::string& fixed : study.fixed_overrides) {
        const std::string key = fixed.substr(0, fixed.find('='));
        if (inside(key, p.key)) {
          throw ConfigError(p.values.front().where + ": " + p.key + ": varied, and also fixed by " +
                            key + " (set: or --set)");
        }
      }
    }
  }
}

// The base scenario, then each `set:` override on top of it, so an error names its own place.
void checkFixedOverrides(const StudySpec& study, const ConfigValue& scenario,
                         const std::vector<ConfigValue>& fixed,
                         const sim::ResourceLocator& resources) {
  try {
    loadScenario(study.scenario, {}, resources);
  } catch (const ConfigError& e) {
    scenario.fail("the scenario is invalid: " + std::string(e.what()));
  }
  for (size_t i = 0; i < fixed.size(); ++i) {
    try {
      loadScenario(
          study.scenario,
          {study.fixed_overrides.begin(), study.fixed_overrides.begin() + static_cast<long>(i) + 1},
          resources);
    } catch (const ConfigError& e) {
      fixed[i].fail("the scenario rejects this override: " + std::string(e.what()));
    }
  }
}

std::string resolveScenario(const std::string& typed, const std::string& study_path,
                            const sim::ResourceLocator& resources) {
  const fs::path beside = fs::path(study_path).parent_path() / typed;
  std::error_code ec;
  if (fs::is_regular_file(beside, ec)) return beside.string();
  return resources.scenarioPath(typed);
}

// The command line's --set overrides on top of the study's, each checked on its own.
void addCommandLineOverrides(StudySpec& study, const std::vector<std::string>& overrides,
                             const sim::ResourceLocator& resources) {
  for (const std::string& o : overrides) {
    study.fixed_overrides.push_back(o);
    loadScenario(study.scenario, study.fixed_overrides, resources);  // errors name the --set
  }
}

}  // namespace

bool StudyParameter::numeric() const {
  for (const ParameterValue& v : values) {
    if (!v.number) return false;
  }
  return true;
}

std::string StudyParameter::label() const { return unit.empty() ? key : key + " (" + unit + ")"; }

const std::vector<std::string>& defaultStudyMetrics() {
  static const std::vector<std::string> metrics = {"slam.ate_rmse_m", "slam.online.ate_rmse_m",
                                                   "slam.rpe_per_m", "slam.map.iou",
                                                   "route.end_error_m"};
  return metrics;
}

std::string resolveStudyPath(const std::string& typed, const sim::ResourceLocator& resources) {
  std::error_code ec;
  if (fs::exists(typed, ec)) return typed;
  const std::string shipped = resources.root() + "/scenarios/studies/" + typed + ".yaml";
  if (fs::exists(shipped, ec)) return shipped;
  const std::string under_root = resources.root() + "/" + typed;
  if (fs::exists(under_root, ec)) return under_root;
  return typed;
}

bool isStudyFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["vary"].IsDefined();
  } catch (const YAML::Exception&) {
    return true;  // the study loader reports where the YAML is broken
  }
}

StudySpec loadStudy(const std::string& path, const sim::ResourceLocator& resources,
                    const std::vector<std::string>& overrides) {
  const ConfigNode root = ConfigNode::loadFile(path, {});
  StudySpec study;
  study.source = path;
  study.text = core::readFile(path);
  study.name = root.getString("name", fs::path(path).stem().string());
  study.description = root.getString("description", "");
  const ConfigValue scenario = root.requireValue("scenario");
  study.scenario = resolveScenario(root.requireString("scenario"), path, resources);
  const ConfigNode fixed = root.child("set");
  std::vector<ConfigValue> fixed_values;
  for (const std::string& key : fixed.keys()) {
    fixed_values.push_back(fixed.requireValue(key));
    study.fixed_overrides.push_back(key + "=" + fixed_values.back().text);
  }
  for (const ConfigNode& item : root.requireSectionList("vary")) {
    study.dimensions.push_back(readDimension(item));
  }
  study.seeds = readSeeds(root);
  checkRunCount(study, root.requireValue("vary").where + ": vary");
  if (root.has("metrics")) {
    study.metrics = readMetrics(root);
    study.metrics_listed = true;
  } else {
    study.metrics = defaultStudyMetrics();
  }
  if (root.has("plots")) study.metric_plots = readMetricPlots(root);
  root.done();
  checkFixedOverrides(study, scenario, fixed_values, resources);
  addCommandLineOverrides(study, overrides, resources);
  checkDistinctKeys(study);
  checkValuesAgainstScenario(study, resources);
  return study;
}

StudySpec quickStudy(const std::string& scenario, const std::vector<std::string>& vary,
                     int seed_count, const sim::ResourceLocator& resources,
                     const std::vector<std::string>& overrides) {
  StudySpec study;
  study.source = "command line";
  study.scenario = resources.scenarioPath(scenario);
  study.name = fs::path(study.scenario).stem().string() + "_sweep";
  study.metrics = defaultStudyMetrics();
  for (const std::string& option : vary) {
    // key=v1,v2,... or key=start:stop:step, parsed as the equivalent study entry so both take
    // the same checks.
    const std::string where = "--vary " + option;
    const size_t eq = option.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == option.size()) {
      throw ConfigError(where + ": expected key=v1,v2,... or key=start:stop:step");
    }
    const std::string key = option.substr(0, eq);
    const std::string list = option.substr(eq + 1);
    std::string yaml = "key: " + key + "\n";
    size_t colons = 0;
    for (char c : list) colons += c == ':';
    if (colons == 2 && list.find(',') == std::string::npos) {
      const size_t a = list.find(':');
      const size_t b = list.find(':', a + 1);
      yaml += "range: {start: " + list.substr(0, a) + ", stop: " + list.substr(a + 1, b - a - 1) +
              ", step: " + list.substr(b + 1) + "}\n";
    } else {
      yaml += "values: [" + list + "]\n";
    }
    try {
      study.dimensions.push_back(readDimension(ConfigNode::loadString(yaml, where)));
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      throw ConfigError(where + ": " + message.substr(message.find(": ") + 2));
    }
    for (ParameterValue& v : study.dimensions.back().parameters.front().values) v.where = where;
  }
  if (study.dimensions.empty()) throw ConfigError("sweep: give at least one --vary key=values");
  if (seed_count < 1) throw ConfigError("--seeds: must be at least 1");
  for (int s = 1; s <= seed_count; ++s) study.seeds.push_back(static_cast<std::uint64_t>(s));
  checkRunCount(study, "--vary");
  std::string text = "scenario: " + scenario + "\n";
  for (const std::string& o : overrides) text += "# --set " + o + "\n";
  text += "vary:\n";
  for (const std::string& option : vary) text += "  # --vary " + option + "\n";
  study.text = text + "seeds: {first: 1, count: " + std::to_string(seed_count) + "}\n";
  addCommandLineOverrides(study, overrides, resources);
  checkDistinctKeys(study);
  checkValuesAgainstScenario(study, resources);
  return study;
}

}  // namespace slamsim::harness
