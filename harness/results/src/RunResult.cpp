#include "harness/results/RunResult.h"

#include "harness/outputs/SlamOutputs.h"

namespace slamsim::harness {
namespace {

nlohmann::ordered_json errorsJson(const core::TrajectoryErrors& t) {
  return {{"poses", t.poses},
          {"ate_rmse_m", t.ate_rmse},
          {"ate_rmse_aligned_m", t.ate_rmse_aligned},
          {"ate_max_m", t.ate_max},
          {"ate_x_rmse_m", t.ate_x_rmse},
          {"ate_y_rmse_m", t.ate_y_rmse},
          {"yaw_rmse_rad", t.yaw_rmse},
          {"rpe_per_m", t.rpe_per_m},
          {"rpe_per_s_m", t.rpe_per_s},
          {"rpe_rot_per_s_rad", t.rpe_rot_per_s}};
}

nlohmann::ordered_json errors3dJson(const core::Trajectory3dErrors& t) {
  return {{"poses", t.poses},
          {"ate_rmse_m", t.ate_rmse},
          {"ate_rmse_aligned_m", t.ate_rmse_aligned},
          {"ate_max_m", t.ate_max},
          {"distance_m", t.distance},
          {"end_error_m", t.end_error},
          {"error_rate", t.error_rate},
          {"drift_per_100m_m", t.drift_per_100m}};
}

}  // namespace

bool RunResult::allExpectationsPassed() const {
  for (const ExpectationResult& e : expectations) {
    if (!e.passed) return false;
  }
  return true;
}

nlohmann::ordered_json RunResult::metricsJson() const {
  nlohmann::ordered_json j;
  j["sim_duration_s"] = sim_duration;
  j["physics_steps"] = physics_steps;
  if (!has_route) {
    j["drive"] = {{"commands", drive_commands}};
  } else {
    j["route"] = {{"length_m", route_length},
                  {"completed", route_completed},
                  {"completion_time_s", route_completion_time},
                  {"end_error_m", route_end_error}};
    if (drive_commands > 0) j["drive"] = {{"commands", drive_commands}};
  }
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ExpectationResult& e : expectations) {
    list.push_back(
        {{"key", e.key}, {"value", e.value}, {"threshold", e.threshold}, {"passed", e.passed}});
  }
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [stream, n] : sensor_counts) counts[stream] = n;
  j["sensors"] = counts;
  if (trajectory_errors) {
    j["slam"] = errorsJson(*trajectory_errors);
    if (online_errors) j["slam"]["online"] = errorsJson(*online_errors);
    if (map_agreement) {
      j["slam"]["map"] = {{"precision", map_agreement->precision},
                          {"recall", map_agreement->recall},
                          {"iou", map_agreement->iou},
                          {"estimated_occupied_cells", map_agreement->estimated_occupied},
                          {"true_occupied_cells", map_agreement->true_occupied}};
    }
    if (trajectory3d_errors) {
      j["slam"]["3d"] = errors3dJson(*trajectory3d_errors);
      if (online3d_errors) j["slam"]["3d"]["online"] = errors3dJson(*online3d_errors);
    }
    if (map_cloud_distance) {
      j["slam"]["map_cloud"] = {{"points", map_cloud_distance->points},
                                {"mean_distance_m", map_cloud_distance->mean},
                                {"p95_distance_m", map_cloud_distance->p95}};
    }
    if (loop_closures) {
      j["slam"]["loop_closures"] = {{"accepted", loop_closures->accepted},
                                    {"true", loop_closures->true_closures},
                                    {"false", loop_closures->false_closures},
                                    {"precision", loop_closures->precision}};
    }
    j["slam"]["pipeline"] = countersJson(slam_counters);
  }
  if (!faults.empty()) {
    nlohmann::ordered_json by_name = nlohmann::ordered_json::object();
    for (const FaultOutcome& f : faults) by_name[f.fault.name] = f.toJson();
    j["faults"] = by_name;
  }
  j["expectations"] = list;
  j["passed"] = allExpectationsPassed();
  j["timing"] = timingJson(wall_time, sim_duration, slam_counters, "slam_");
  return j;
}

}  // namespace slamsim::harness
