#include "harness/ScenarioRunner.h"

#include <limits>

#include "harness/FaultReport.h"
#include "harness/LiveRun.h"
#include "harness/ProcessUsage.h"
#include "harness/RunReport.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapImage.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/TumTrajectory.h"

#ifndef SLAMSIM_VERSION
#define SLAMSIM_VERSION "unknown"
#endif
#ifndef SLAMSIM_GIT_REVISION
#define SLAMSIM_GIT_REVISION "unknown"
#endif

namespace slamsim::harness {

void evaluateExpectations(const ScenarioConfig& config, RunResult& result) {
  if (config.expect.route_end_error_max) {
    const double limit = *config.expect.route_end_error_max;
    result.expectations.push_back(
        {"route_end_error_max", result.route_end_error, limit, result.route_end_error <= limit});
  }
  if (config.expect.ate_rmse_max && result.trajectory_errors) {
    const double v = result.trajectory_errors->ate_rmse;
    result.expectations.push_back(
        {"ate_rmse_max", v, *config.expect.ate_rmse_max, v <= *config.expect.ate_rmse_max});
  }
  if (config.expect.map_iou_min && result.map_agreement) {
    const double v = result.map_agreement->iou;
    result.expectations.push_back(
        {"map_iou_min", v, *config.expect.map_iou_min, v >= *config.expect.map_iou_min});
  }
  if (config.expect.map_precision_min && result.map_agreement) {
    const double v = result.map_agreement->precision;
    result.expectations.push_back({"map_precision_min", v, *config.expect.map_precision_min,
                                   v >= *config.expect.map_precision_min});
  }
  if (config.expect.ate_3d_rmse_max && result.trajectory3d_errors) {
    const double v = result.trajectory3d_errors->ate_rmse;
    result.expectations.push_back({"ate_3d_rmse_max", v, *config.expect.ate_3d_rmse_max,
                                   v <= *config.expect.ate_3d_rmse_max});
  }
  if (config.expect.error_rate_max && result.trajectory3d_errors) {
    const double v = result.trajectory3d_errors->error_rate;
    result.expectations.push_back(
        {"error_rate_max", v, *config.expect.error_rate_max, v <= *config.expect.error_rate_max});
  }
  if (config.expect.map_cloud_mean_max) {
    // No map, or none that could be scored: the expectation fails rather than vanishing.
    const double v = result.map_cloud_distance ? result.map_cloud_distance->mean
                                               : std::numeric_limits<double>::infinity();
    result.expectations.push_back({"map_cloud_mean_max", v, *config.expect.map_cloud_mean_max,
                                   v <= *config.expect.map_cloud_mean_max});
  }
  if (config.expect.route_complete) {
    const bool wanted = *config.expect.route_complete;
    result.expectations.push_back({"route_complete", result.route_completed ? 1.0 : 0.0,
                                   wanted ? 1.0 : 0.0, result.route_completed == wanted});
  }
}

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
    nlohmann::ordered_json counters = nlohmann::ordered_json::object();
    for (const core::PipelineCounter& c : slam_counters) {
      if (!c.timing) counters[c.name] = c.value;
    }
    j["slam"]["pipeline"] = counters;
  }
  if (!faults.empty()) {
    nlohmann::ordered_json by_name = nlohmann::ordered_json::object();
    for (const FaultOutcome& f : faults) by_name[f.fault.name] = f.toJson();
    j["faults"] = by_name;
  }
  j["expectations"] = list;
  j["passed"] = allExpectationsPassed();
  j["timing"] = {{"wall_time_s", wall_time},
                 {"real_time_factor", wall_time > 0.0 ? sim_duration / wall_time : 0.0}};
  const ProcessUsage usage = ProcessUsage::now();
  j["timing"]["cpu_time_s"] = usage.cpu_time_s;
  j["timing"]["peak_rss_mb"] = usage.peak_rss_mb;
  for (const core::PipelineCounter& c : slam_counters) {
    if (c.timing) j["timing"]["slam_" + c.name] = c.value;
  }
  return j;
}

RunResult runScenario(const ScenarioConfig& config, const RunOptions& options) {
  LiveRun run(config, options);
  const std::int64_t steps_per_report = std::max<std::int64_t>(1, run.stepsFor(1.0));
  while (!run.reachedEnd()) {
    run.advance(steps_per_report);
    if (options.progress) options.progress(run.time(), config.duration, run.wallTime());
  }
  RunResult result = run.finish();
  evaluateExpectations(config, result);
  result.wall_time = run.wallTime();
  return result;
}

nlohmann::ordered_json versionsJson() {
  return {{"slamsim", SLAMSIM_VERSION},
          {"git", SLAMSIM_GIT_REVISION},
          {"mujoco", mj_version()},
          {"compiler", __VERSION__}};
}

nlohmann::ordered_json runJson(const ScenarioConfig& config) {
  nlohmann::ordered_json j;
  j["scenario"] = config.source;
  j["seed"] = config.seed;
  j["config"] = config.toJson();
  j["versions"] = versionsJson();
  return j;
}

void writeRunOutputs(const std::string& dir, const ScenarioConfig& config,
                     const RunResult& result) {
  core::writeTum(dir + "/gt.tum", result.ground_truth);
  const nlohmann::ordered_json run = runJson(config);
  core::writeFileAtomically(dir + "/run.json", run.dump(2) + "\n");
  const nlohmann::ordered_json metrics = result.metricsJson();
  core::writeFileAtomically(dir + "/metrics.json", metrics.dump(2) + "\n");
  if (!result.estimate.empty()) {
    core::writeTum(dir + "/estimate.tum", result.estimate);
    core::writeTum(dir + "/estimate_online.tum", result.estimate_online);
  }
  if (!result.map_cloud.empty()) {
    core::writeFileAtomically(dir + "/map.pcd", core::encodePcdPoints(result.map_cloud));
  }
  for (const core::PipelineFile& f : result.slam_files) {
    core::writeFileAtomically(dir + "/" + f.name, f.content);
  }
  std::string overlay;
  if (result.map) {
    core::writeMapServer(dir + "/map", *result.map);
    core::writeFileAtomically(dir + "/map.png", core::encodeMapPng(*result.map));
    if (result.floor_plan) {
      overlay = core::encodeOverlayPng(*result.map, *result.floor_plan);
      core::writeFileAtomically(dir + "/overlay.png", overlay);
    }
  }
  RunReportInput report{
      config.name, result.ground_truth, result.estimate, result.estimate_online, overlay, metrics,
      run};
  report.metrics.erase("timing");  // the page stays the same bytes for the same run
  core::writeFileAtomically(dir + "/report.html", runReportHtml(report));
}

}  // namespace slamsim::harness
