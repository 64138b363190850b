#include "harness/dataset/DatasetRun.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "config/ConfigNode.h"
#include "harness/outputs/SlamOutputs.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {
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

// The relations file to score: the one given, else LOG's stem + ".relations" when it exists
// (intel.clf.bz2 -> intel.relations), as the Freiburg benchmark ships them.
std::string relationsFor(const DatasetOptions& options) {
  if (!options.relations_path.empty()) return options.relations_path;
  std::string stem = options.log_path;
  for (const char* ext : {".bz2", ".clf", ".log"}) {
    const std::string e(ext);
    if (stem.size() > e.size() && stem.compare(stem.size() - e.size(), e.size(), e) == 0) {
      stem.resize(stem.size() - e.size());
    }
  }
  const std::string beside = stem + ".relations";
  return std::filesystem::is_regular_file(beside) ? beside : std::string();
}

// The pipeline's settings from its defaults and the --set overrides.
std::shared_ptr<const core::PipelineSettings> readSettings(const core::PipelineEntry& entry,
                                                           const DatasetOptions& options) {
  const config::ConfigNode slam = config::ConfigNode::loadString("{}", "--set", options.overrides);
  std::shared_ptr<const core::PipelineSettings> settings = entry.read(slam);
  slam.done();
  return settings;
}

// A CARMEN log has wheel odometry (inside every laser line) and 2D scans, nothing else.
void checkInputs(const core::PipelineEntry& entry, const std::string& log_path) {
  const core::MessageKinds in_log = {core::MessageKind::kOdometry, core::MessageKind::kLidar2d};
  for (core::MessageKind kind : entry.inputs.required.list()) {
    if (in_log.contains(kind)) continue;
    throw config::ConfigError("--pipeline " + entry.name + ": needs " +
                              core::messageKindDescription(kind) + ", and " + log_path +
                              " has none (CARMEN logs carry odometry and laser only)");
  }
}

std::map<double, core::Pose2> byTime(const std::vector<core::StampedPose3>& poses) {
  std::map<double, core::Pose2> out;
  for (const core::StampedPose3& p : poses) out[p.time] = core::toPose2(p);
  return out;
}

}  // namespace

nlohmann::ordered_json DatasetResult::metricsJson(const DatasetOptions& options) const {
  nlohmann::ordered_json j;
  j["log"] = options.log_path;
  j["pipeline"] = options.pipeline;
  j["seed"] = options.seed;
  j["settings"] = settings;
  j["scans"] = scans;
  j["no_return_range_m"] = no_return_range;
  j["data_duration_s"] = data_duration;
  j["counters"] = countersJson(counters);
  if (relations) {
    j["relations_file"] = relations_path;
    j["relations"] = relationsJson(*relations);
    j["relations_online"] = relationsJson(*online_relations);
    j["relations_raw_odometry"] = relationsJson(*odometry_relations);
  }
  j["timing"] = timingJson(wall_time, data_duration, counters, "");
  return j;
}

DatasetResult runDataset(const DatasetOptions& options) {
  const core::PipelineEntry* entry = nullptr;
  try {
    entry = &core::PipelineRegistry::instance().find(options.pipeline);
  } catch (const config::ConfigError& e) {
    throw config::ConfigError("--pipeline " + options.pipeline + ": " + e.what());
  }
  checkInputs(*entry, options.log_path);
  const std::shared_ptr<const core::PipelineSettings> settings = readSettings(*entry, options);
  DatasetResult result;
  result.settings = settings->echo();
  result.relations_path = relationsFor(options);
  std::vector<core::Relation> relations;
  if (!result.relations_path.empty()) relations = core::readRelations(result.relations_path);

  const auto wall_start = std::chrono::steady_clock::now();
  const core::CarmenLog log = core::readCarmenLog(options.log_path);
  if (log.lasers == 0) {
    throw core::IoError(options.log_path + ": no laser messages (FLASER or ROBOTLASER1)");
  }
  result.no_return_range = log.no_return_range;

  std::unique_ptr<core::SlamPipeline> pipeline;
  const bool uses_odometry = entry->inputs.used().contains(core::MessageKind::kOdometry);
  std::vector<double> stamps;  // each scan's original stamp, the key of the relations
  std::vector<core::StampedPose3> odometry;
  std::vector<core::PoseEstimate> online;
  for (const core::CarmenMessage& m : log.messages) {
    if (m.kind != core::CarmenMessage::Kind::kLaser) continue;
    // The map frame is the first odometry pose; the filters integrate the monotonic time
    // (Intel's stamps jitter backwards), the outputs keep the original stamps.
    if (!pipeline) pipeline = entry->create(*settings, m.odometry, options.seed);
    if (uses_odometry) pipeline->addOdometry({m.monotonic_time, m.odometry, std::nullopt});
    core::LidarScan scan = m.scan;
    scan.time = m.monotonic_time;
    online.push_back(pipeline->addScan(scan, m.odometry.between(m.laser)));
    stamps.push_back(m.time);
    odometry.push_back(core::toPose3(m.odometry, m.time));
  }
  pipeline->finish();
  const std::vector<core::PoseEstimate> final_poses = pipeline->trajectory();
  for (size_t i = 0; i < stamps.size(); ++i) {
    result.estimate.push_back(core::toPose3(final_poses.at(i).pose, stamps[i]));
    result.estimate_online.push_back(core::toPose3(online[i].pose, stamps[i]));
  }
  result.scans = static_cast<int>(stamps.size());
  result.map = pipeline->map();
  result.counters = pipeline->counters();
  result.files = pipeline->files();
  result.data_duration = log.messages.back().monotonic_time - log.messages.front().monotonic_time;
  if (!relations.empty()) {
    result.relations = core::evaluateRelations(byTime(result.estimate), relations);
    result.online_relations = core::evaluateRelations(byTime(result.estimate_online), relations);
    result.odometry_relations = core::evaluateRelations(byTime(odometry), relations);
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

void writeDatasetOutputs(const std::string& dir, const DatasetOptions& options,
                         const DatasetResult& result) {
  const std::vector<Eigen::Vector3f> no_cloud;
  writeSlamOutputs(
      dir, {result.estimate, result.estimate_online, &result.map, nullptr, no_cloud, result.files});
  core::writeFileAtomically(dir + "/metrics.json", result.metricsJson(options).dump(2) + "\n");
}

}  // namespace slamsim::harness
