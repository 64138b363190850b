#include "scenario/DatasetRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "slam_core/config/ConfigNode.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"
#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/pipelines/LidarOdometry.h"

namespace slamsim::scenario {
namespace {

nlohmann::ordered_json relationsJson(const core::RelationsResult& r) {
  return {{"used", r.used},
          {"missing", r.missing},
          {"trans_abs_mean_m", r.trans_mean},
          {"trans_abs_std_m", r.trans_std},
          {"trans_sq_mean_m2", r.trans_sq_mean},
          {"trans_sq_std_m2", r.trans_sq_std},
          {"rot_abs_mean_deg", r.rot_mean * 180.0 / M_PI},
          {"rot_abs_std_deg", r.rot_std * 180.0 / M_PI},
          {"rot_sq_mean_deg2", r.rot_sq_mean * std::pow(180.0 / M_PI, 2)},
          {"rot_sq_std_deg2", r.rot_sq_std * std::pow(180.0 / M_PI, 2)}};
}

}  // namespace

const std::vector<std::string>& datasetPipelines() {
  static const std::vector<std::string> names = {"lidar_odom"};
  return names;
}

nlohmann::ordered_json DatasetResult::metricsJson(const DatasetOptions& options) const {
  nlohmann::ordered_json j;
  j["log"] = options.log_path;
  j["pipeline"] = options.pipeline;
  j["matcher"] = options.matcher;
  j["scans"] = scans;
  j["failed_matches"] = failed_matches;
  j["no_return_range_m"] = no_return_range;
  j["data_duration_s"] = data_duration;
  if (relations) j["relations"] = relationsJson(*relations);
  if (odometry_relations) j["relations_raw_odometry"] = relationsJson(*odometry_relations);
  j["timing"] = {{"wall_time_s", wall_time},
                 {"real_time_factor", wall_time > 0.0 ? data_duration / wall_time : 0.0}};
  return j;
}

DatasetResult runDataset(const DatasetOptions& options) {
  const auto& pipelines = datasetPipelines();
  if (std::find(pipelines.begin(), pipelines.end(), options.pipeline) == pipelines.end()) {
    throw core::ConfigError("--pipeline " + options.pipeline +
                            ": unknown pipeline (expected: lidar_odom)");
  }
  if (options.matcher != "icp" && options.matcher != "correlative") {
    throw core::ConfigError("--matcher " + options.matcher +
                            ": unknown matcher (expected: icp, correlative)");
  }
  std::vector<core::Relation> relations;
  if (!options.relations_path.empty()) relations = core::readRelations(options.relations_path);
  const auto wall_start = std::chrono::steady_clock::now();
  const core::CarmenLog log = core::readCarmenLog(options.log_path);
  if (log.lasers == 0)
    throw core::IoError(options.log_path + ": no laser messages (FLASER or ROBOTLASER1)");

  DatasetResult result;
  result.no_return_range = log.no_return_range;
  core::LidarOdometrySettings settings;
  if (options.matcher == "correlative") {
    settings.matcher = core::LidarOdometrySettings::Matcher::kCorrelativeIcp;
  }
  core::LidarOdometry pipeline(settings);
  core::OccupancyGrid grid;
  std::map<double, core::Pose2> trajectory, odometry;
  double first = 0.0, last = 0.0;
  for (const core::CarmenMessage& m : log.messages) {
    if (m.kind != core::CarmenMessage::Kind::kLaser) continue;
    if (result.scans == 0) first = m.time;
    last = m.time;
    const core::Pose2 laser_in_base = m.odometry.between(m.laser);
    const core::Pose2 pose = pipeline.process(m.scan, m.odometry, laser_in_base);
    grid.insert(m.scan, pose.compose(laser_in_base));
    result.estimate.push_back(core::toPose3(pose, m.time));
    trajectory[m.time] = pose;
    odometry[m.time] = m.odometry;
    ++result.scans;
  }
  result.failed_matches = pipeline.failedMatches();
  result.map = grid.toRaster();
  result.data_duration = last - first;
  if (!relations.empty()) {
    result.relations = core::evaluateRelations(trajectory, relations);
    result.odometry_relations = core::evaluateRelations(odometry, relations);
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace slamsim::scenario
