#include "harness/results/Expectations.h"

#include <limits>

#include "config/ConfigNode.h"

namespace slamsim::harness {
namespace {

using config::Range;

std::optional<double> routeEndError(const RunResult& r) { return r.route_end_error; }
std::optional<double> routeCompleted(const RunResult& r) { return r.route_completed ? 1.0 : 0.0; }
std::optional<double> ateRmse(const RunResult& r) {
  if (!r.trajectory_errors) return std::nullopt;
  return r.trajectory_errors->ate_rmse;
}
std::optional<double> mapIou(const RunResult& r) {
  if (!r.map_agreement) return std::nullopt;
  return r.map_agreement->iou;
}
std::optional<double> mapPrecision(const RunResult& r) {
  if (!r.map_agreement) return std::nullopt;
  return r.map_agreement->precision;
}
std::optional<double> ate3dRmse(const RunResult& r) {
  if (!r.trajectory3d_errors) return std::nullopt;
  return r.trajectory3d_errors->ate_rmse;
}
std::optional<double> errorRate(const RunResult& r) {
  if (!r.trajectory3d_errors) return std::nullopt;
  return r.trajectory3d_errors->error_rate;
}
std::optional<double> mapCloudMean(const RunResult& r) {
  if (!r.map_cloud_distance) return std::nullopt;
  return r.map_cloud_distance->mean;
}

bool holds(Comparison c, double value, double threshold) {
  switch (c) {
    case Comparison::kAtMost:
      return value <= threshold;
    case Comparison::kAtLeast:
      return value >= threshold;
    case Comparison::kEquals:
      break;
  }
  return value == threshold;
}

}  // namespace

const std::vector<ExpectationRow>& expectationTable() {
  using N = ExpectationNeeds;
  using C = Comparison;
  static const std::vector<ExpectationRow> table = {
      // m, final ground-truth position vs the route's goal
      {"route_end_error_max", false, Range::positive(), N::kRoute, C::kAtMost, routeEndError,
       false},
      // the follower reached the goal within the duration
      {"route_complete", true, Range::any(), N::kRoute, C::kEquals, routeCompleted, false},
      // m, SLAM estimate vs ground truth, without alignment
      {"ate_rmse_max", false, Range::positive(), N::kSlam, C::kAtMost, ateRmse, false},
      // estimated occupancy map vs the floor plan
      {"map_iou_min", false, Range::closed(0.0, 1.0), N::kOccupancyMap, C::kAtLeast, mapIou, false},
      {"map_precision_min", false, Range::closed(0.0, 1.0), N::kOccupancyMap, C::kAtLeast,
       mapPrecision, false},
      // 3D pipelines: the 3D ATE, the end-point error per distance travelled, and the 3D map's
      // mean distance to the world's surfaces (a map that could not be scored fails)
      {"ate_3d_rmse_max", false, Range::positive(), N::kSlam3d, C::kAtMost, ate3dRmse, false},
      {"error_rate_max", false, Range::positive(), N::kSlam3d, C::kAtMost, errorRate, false},
      {"map_cloud_mean_max", false, Range::positive(), N::kSlam3d, C::kAtMost, mapCloudMean, true},
  };
  return table;
}

ExpectConfig ExpectConfig::read(const config::ConfigNode& node) {
  ExpectConfig expect;
  for (const ExpectationRow& row : expectationTable()) {
    if (!node.has(row.key)) continue;
    const double value = row.boolean ? (node.getBool(row.key, true) ? 1.0 : 0.0)
                                     : node.getDouble(row.key, 0.0, row.range);
    expect.set_.emplace_back(&row, value);
  }
  node.done();
  return expect;
}

std::optional<double> ExpectConfig::threshold(const std::string& key) const {
  for (const auto& [row, value] : set_) {
    if (key == row->key) return value;
  }
  return std::nullopt;
}

std::optional<std::string> ExpectConfig::firstNeeding(ExpectationNeeds needs) const {
  for (const auto& [row, value] : set_) {
    if (row->needs == needs) return std::string(row->key);
  }
  return std::nullopt;
}

nlohmann::ordered_json ExpectConfig::toJson() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [row, value] : set_) {
    if (row->boolean) {
      j[row->key] = value != 0.0;
    } else {
      j[row->key] = value;
    }
  }
  return j;
}

std::vector<ExpectationResult> ExpectConfig::evaluate(const RunResult& run) const {
  std::vector<ExpectationResult> results;
  for (const auto& [row, threshold] : set_) {
    std::optional<double> value = row->figure(run);
    if (!value && !row->missing_fails) continue;
    if (!value) value = std::numeric_limits<double>::infinity();
    results.push_back({row->key, *value, threshold, holds(row->comparison, *value, threshold)});
  }
  return results;
}

}  // namespace slamsim::harness
