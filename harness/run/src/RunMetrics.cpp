#include "harness/run/RunMetrics.h"

#include <algorithm>

#include "harness/run/ScenarioRunner.h"

namespace slamsim::harness {
namespace {

void flattenInto(const nlohmann::ordered_json& node, const std::string& prefix,
                 std::vector<std::pair<std::string, double>>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flattenInto(*it, path, out);
    } else if (it->is_boolean()) {
      out.emplace_back(path, it->get<bool>() ? 1.0 : 0.0);
    } else if (it->is_number()) {
      out.emplace_back(path, it->get<double>());
    }
  }
}

// metrics.json of a run with every optional part present, so its keys are all a run can report.
std::vector<std::string> fullRunMetricPaths() {
  RunResult full;
  full.trajectory_errors = core::TrajectoryErrors{};
  full.online_errors = core::TrajectoryErrors{};
  full.map_agreement = core::MapAgreement{};
  full.loop_closures = core::LoopClosureLabels{};
  full.trajectory3d_errors = core::Trajectory3dErrors{};
  full.online3d_errors = core::Trajectory3dErrors{};
  full.map_cloud_distance = core::CloudDistances{};
  std::vector<std::string> paths;
  for (const auto& [path, value] : flattenMetrics(full.metricsJson())) paths.push_back(path);
  std::sort(paths.begin(), paths.end());
  return paths;
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::pair<std::string, double>> flattenMetrics(const nlohmann::ordered_json& metrics) {
  std::vector<std::pair<std::string, double>> out;
  if (!metrics.is_object()) return out;
  nlohmann::ordered_json kept = metrics;
  kept.erase("timing");
  kept.erase("expectations");
  flattenInto(kept, "", out);
  return out;
}

std::vector<std::string> knownMetrics() {
  static const std::vector<std::string> paths = fullRunMetricPaths();
  return paths;
}

bool isKnownMetric(const std::string& path) {
  const std::vector<std::string> known = knownMetrics();
  if (std::binary_search(known.begin(), known.end(), path)) return true;
  const auto named = [&path](const std::string& prefix) {
    return startsWith(path, prefix) && path.size() > prefix.size();
  };
  return named("slam.pipeline.") || named("faults.") || named("sensors.");
}

std::string metricUnit(const std::string& path) {
  const std::string leaf = path.substr(path.find_last_of('.') + 1);
  if (leaf == "rpe_per_m") return "m/m";
  if (leaf == "rpe_per_s_m") return "m/s";
  if (leaf == "rpe_rot_per_s_rad") return "rad/s";
  if (endsWith(leaf, "_m")) return "m";
  if (endsWith(leaf, "_rad")) return "rad";
  if (endsWith(leaf, "_s")) return "s";
  return "";
}

}  // namespace slamsim::harness
