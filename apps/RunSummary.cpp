#include "RunSummary.h"

#include <cstdio>

namespace slamsim::app {

void printRunSummary(const harness::ScenarioConfig& config, const harness::RunResult& result,
                     const std::string& out, bool record_sensors) {
  std::printf("%s: %.1f s simulated in %.2f s wall (%.1fx real time), seed %llu\n",
              config.name.c_str(), result.sim_duration, result.wall_time,
              result.wall_time > 0 ? result.sim_duration / result.wall_time : 0.0,
              static_cast<unsigned long long>(config.seed));
  if (!config.route.waypoints.empty()) {
    std::printf("route: %.2f m, %s, end error %.3f m\n", result.route_length,
                result.route_completed ? "completed" : "NOT completed", result.route_end_error);
  }
  if (!config.drive.empty()) std::printf("drive: %zu commands\n", config.drive.size());
  for (const auto& e : result.expectations) {
    std::printf("expect %-22s value %.4f threshold %.4f  %s\n", e.key.c_str(), e.value, e.threshold,
                e.passed ? "ok" : "FAILED");
  }
  std::string slam_files;
  if (!result.estimate.empty()) slam_files = ",estimate.tum,estimate_online.tum";
  if (result.map) {
    slam_files += ",map.pgm,map.yaml,map.png";
    if (result.floor_plan) slam_files += ",overlay.png";
  }
  if (!result.map_cloud.empty()) slam_files += ",map.pcd";
  for (const core::PipelineFile& f : result.slam_files) slam_files += "," + f.name;
  std::printf("outputs: %s/{gt.tum,run.json,metrics.json,report.html%s%s}\n", out.c_str(),
              slam_files.c_str(), record_sensors ? ",sensors/" : "");
  if (result.trajectory_errors) {
    std::printf("slam %s: ATE RMSE %.4f m (aligned %.4f), RPE %.4f m/m",
                config.slam->name().c_str(), result.trajectory_errors->ate_rmse,
                result.trajectory_errors->ate_rmse_aligned, result.trajectory_errors->rpe_per_m);
    if (result.map_agreement) {
      std::printf(", map precision %.3f recall %.3f IoU %.3f", result.map_agreement->precision,
                  result.map_agreement->recall, result.map_agreement->iou);
    }
    std::printf("\n");
    if (result.online_errors) {
      std::printf("slam online poses: ATE RMSE %.4f m\n", result.online_errors->ate_rmse);
    }
    if (result.trajectory3d_errors) {
      const core::Trajectory3dErrors& e = *result.trajectory3d_errors;
      std::printf(
          "slam 3D: ATE RMSE %.4f m (aligned %.4f), error rate %.2f %% over %.1f m, "
          "drift %.3f m per 100 m\n",
          e.ate_rmse, e.ate_rmse_aligned, 100.0 * e.error_rate, e.distance, e.drift_per_100m);
    }
    if (result.map_cloud_distance) {
      std::printf(
          "slam 3D map: %zu points, distance to the world's surfaces mean %.3f m, "
          "95th percentile %.3f m\n",
          result.map_cloud_distance->points, result.map_cloud_distance->mean,
          result.map_cloud_distance->p95);
    }
    if (result.loop_closures && result.loop_closures->accepted > 0) {
      std::printf("loop closures: %zu accepted, %zu false (precision %.3f)\n",
                  result.loop_closures->accepted, result.loop_closures->false_closures,
                  result.loop_closures->precision);
    }
  }
}

}  // namespace slamsim::app
