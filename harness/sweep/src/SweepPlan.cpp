#include "harness/sweep/SweepPlan.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "config/ConfigNode.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::harness {
namespace {

using config::ConfigError;

// The value index of each dimension at every point, the last dimension varying fastest.
std::vector<std::vector<size_t>> dimensionProduct(const std::vector<StudyDimension>& dimensions) {
  std::vector<std::vector<size_t>> points(1);
  for (const StudyDimension& d : dimensions) {
    std::vector<std::vector<size_t>> next;
    for (const std::vector<size_t>& p : points) {
      for (size_t i = 0; i < d.size(); ++i) {
        next.push_back(p);
        next.back().push_back(i);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string describePoint(const SweepPlan& plan, size_t point) {
  std::string text;
  for (size_t i = 0; i < plan.parameters.size(); ++i) {
    text += (i ? ", " : "") + plan.parameters[i].key + "=" + plan.points[point][i];
  }
  return text;
}

// Two points that make the same run (values 0.01 and 0.010, a section that sets a key another
// dimension varies) would race for one output folder.
void checkNewRunIsDistinct(const SweepPlan& plan, const StudySpec& study,
                           const std::vector<size_t>& indices,
                           std::map<std::string, size_t>& run_by_id) {
  const PlannedRun& last = plan.runs.back();
  const auto [it, added] = run_by_id.emplace(last.id, plan.runs.size() - 1);
  if (added) return;
  const PlannedRun& earlier = plan.runs[it->second];
  const ParameterValue& first = study.dimensions.front().parameters.front().values[indices[0]];
  throw ConfigError(first.where + ": points " + std::to_string(earlier.point) + " (" +
                    describePoint(plan, earlier.point) + ") and " + std::to_string(last.point) +
                    " (" + describePoint(plan, last.point) + ") give the same run (seed " +
                    std::to_string(last.seed) + "): list each value once");
}

}  // namespace

std::string hashText(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

SweepPlan planSweep(const StudySpec& study, const sim::ResourceLocator& resources) {
  // loadStudy has checked this with the file's line; a StudySpec made in code may not have been.
  double runs = static_cast<double>(study.seeds.size());
  for (const StudyDimension& d : study.dimensions) runs *= static_cast<double>(d.size());
  if (runs > static_cast<double>(kMaxStudyRuns)) {
    throw ConfigError(study.source + ": the study has more than " + std::to_string(kMaxStudyRuns) +
                      " runs");
  }
  SweepPlan plan;
  plan.name = study.name;
  plan.description = study.description;
  plan.source = study.source;
  plan.study_text = study.text;
  plan.scenario = study.scenario;
  plan.seeds = study.seeds;
  plan.metrics = study.metrics;
  plan.metrics_listed = study.metrics_listed;
  plan.metric_plots = study.metric_plots;
  for (size_t d = 0; d < study.dimensions.size(); ++d) {
    for (const StudyParameter& p : study.dimensions[d].parameters) {
      plan.parameters.push_back({p.key, p.unit, p.numeric(), d});
    }
  }
  std::map<std::string, size_t> run_by_id;
  for (const std::vector<size_t>& indices : dimensionProduct(study.dimensions)) {
    std::vector<std::string> texts;
    std::vector<double> numbers;
    std::vector<std::string> overrides = study.fixed_overrides;
    for (size_t d = 0; d < indices.size(); ++d) {
      for (const StudyParameter& p : study.dimensions[d].parameters) {
        const ParameterValue& v = p.values[indices[d]];
        texts.push_back(v.text);
        numbers.push_back(v.number ? *v.number : std::numeric_limits<double>::quiet_NaN());
        overrides.push_back(p.key + "=" + v.text);
      }
    }
    const size_t point = plan.points.size();
    plan.points.push_back(texts);
    plan.point_numbers.push_back(numbers);
    ScenarioConfig config;
    try {
      config = loadScenario(study.scenario, overrides, resources);
    } catch (const ConfigError& e) {
      // Each value alone passed, so name the place of the point's first value.
      const ParameterValue& first = study.dimensions.front().parameters.front().values[indices[0]];
      throw ConfigError(first.where + ": the scenario rejects the combination " +
                        describePoint(plan, point) + ": " + e.what());
    }
    for (const std::uint64_t seed : study.seeds) {
      // `slamsim run --seed S` only sets the seed (readSeeds keeps it in the scenario's range),
      // so the point's configuration with that seed is the run's effective configuration.
      config.seed = seed;
      plan.runs.push_back({hashText(config.toJson().dump()), point, seed, overrides});
      checkNewRunIsDistinct(plan, study, indices, run_by_id);
    }
  }
  return plan;
}

std::vector<const PlannedRun*> shardRuns(const SweepPlan& plan, int index, int count) {
  std::vector<const PlannedRun*> runs;
  for (size_t i = static_cast<size_t>(index); i < plan.runs.size();
       i += static_cast<size_t>(count)) {
    runs.push_back(&plan.runs[i]);
  }
  return runs;
}

nlohmann::ordered_json SweepPlan::toJson() const {
  nlohmann::ordered_json j;
  j["format"] = "slamsim-sweep-1";
  j["name"] = name;
  j["description"] = description;
  j["source"] = source;
  j["scenario"] = scenario;
  j["study_text"] = study_text;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const SweepParameter& p : parameters) {
    params.push_back(
        {{"key", p.key}, {"unit", p.unit}, {"numeric", p.numeric}, {"dimension", p.dimension}});
  }
  j["parameters"] = params;
  j["points"] = points;
  j["seeds"] = seeds;
  j["metrics"] = metrics;
  j["metrics_listed"] = metrics_listed;
  nlohmann::ordered_json plots = nlohmann::ordered_json::array();
  for (const auto& [x, y] : metric_plots) plots.push_back({{"x", x}, {"y", y}});
  j["metric_plots"] = plots;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const PlannedRun& r : runs) {
    list.push_back({{"id", r.id}, {"point", r.point}, {"seed", r.seed}, {"set", r.overrides}});
  }
  j["runs"] = list;
  return j;
}

SweepPlan SweepPlan::fromJson(const nlohmann::ordered_json& j, const std::string& source) {
  SweepPlan plan;
  try {
    if (j.at("format").get<std::string>() != "slamsim-sweep-1") {
      throw ConfigError(source + ": not a sweep manifest of this version of slamsim");
    }
    plan.name = j.at("name").get<std::string>();
    plan.description = j.at("description").get<std::string>();
    plan.source = j.at("source").get<std::string>();
    plan.scenario = j.at("scenario").get<std::string>();
    plan.study_text = j.at("study_text").get<std::string>();
    for (const auto& p : j.at("parameters")) {
      plan.parameters.push_back({p.at("key").get<std::string>(), p.at("unit").get<std::string>(),
                                 p.at("numeric").get<bool>(), p.at("dimension").get<size_t>()});
    }
    plan.points = j.at("points").get<std::vector<std::vector<std::string>>>();
    for (const std::vector<std::string>& texts : plan.points) {
      if (texts.size() != plan.parameters.size()) {
        throw ConfigError(source + ": a point does not list every parameter");
      }
      std::vector<double> numbers;
      for (size_t i = 0; i < texts.size(); ++i) {
        double v = std::numeric_limits<double>::quiet_NaN();
        if (plan.parameters[i].numeric) {
          size_t used = 0;
          v = std::stod(texts[i], &used);
          if (used != texts[i].size()) throw std::invalid_argument(texts[i]);
        }
        numbers.push_back(v);
      }
      plan.point_numbers.push_back(numbers);
    }
    plan.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    plan.metrics = j.at("metrics").get<std::vector<std::string>>();
    plan.metrics_listed = j.at("metrics_listed").get<bool>();
    for (const auto& p : j.value("metric_plots", nlohmann::ordered_json::array())) {
      plan.metric_plots.emplace_back(p.at("x").get<std::string>(), p.at("y").get<std::string>());
    }
    for (const auto& r : j.at("runs")) {
      PlannedRun run{r.at("id").get<std::string>(), r.at("point").get<size_t>(),
                     r.at("seed").get<std::uint64_t>(),
                     r.at("set").get<std::vector<std::string>>()};
      if (run.point >= plan.points.size() || run.id.size() != 16 ||
          run.id.find_first_not_of("0123456789abcdef") != std::string::npos) {
        throw ConfigError(source + ": run '" + run.id + "' is malformed");
      }
      plan.runs.push_back(run);
    }
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source + ": not a valid sweep manifest: " + e.what());
  } catch (const std::invalid_argument&) {
    throw ConfigError(source + ": not a valid sweep manifest: a numeric value is not a number");
  } catch (const std::out_of_range&) {
    throw ConfigError(source + ": not a valid sweep manifest: a numeric value is out of range");
  }
  return plan;
}

}  // namespace slamsim::harness
