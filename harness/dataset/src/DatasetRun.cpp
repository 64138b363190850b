#include "harness/dataset/DatasetRun.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "config/ConfigNode.h"
#include "harness/dataset/MatcherOption.h"
#include "harness/outputs/SlamOutputs.h"
#include "harness/report/RunReport.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"
#include "slam_core/io/MapImage.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {
namespace {

nlohmann::ordered_json relationsJson(const core::RelationsResult& r,
                                     const core::RelationMatch& match) {
  return {{"used", r.used},
          {"missing", match.in_file - r.used},
          {"trans_abs_mean_m", r.trans_mean},
          {"trans_abs_std_m", r.trans_std},
          {"trans_sq_mean_m2", r.trans_sq_mean},
          {"trans_sq_std_m2", r.trans_sq_std},
          {"rot_abs_mean_deg", r.rot_mean * 180.0 / M_PI},
          {"rot_abs_std_deg", r.rot_std * 180.0 / M_PI},
          {"rot_sq_mean_deg2", r.rot_sq_mean * std::pow(180.0 / M_PI, 2)},
          {"rot_sq_std_deg2", r.rot_sq_std * std::pow(180.0 / M_PI, 2)}};
}

nlohmann::ordered_json matchJson(const core::RelationMatch& match, const DatasetOptions& options) {
  return {{"in_file", match.in_file},
          {"used", match.matched.size()},
          {"unmatched", match.unmatched},
          {"ambiguous", match.ambiguous},
          {"max_stamp_offset_s", match.max_offset},
          {"stamp_tolerance_s", options.stamp_tolerance},
          {"min_used_fraction", options.min_relations_used}};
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

// The options that are numbers with a meaning, checked before any work (the CLI's parser
// takes "nan" and "inf" as numbers).
void checkOptions(const DatasetOptions& options) {
  char value[32];
  if (!std::isfinite(options.stamp_tolerance) || options.stamp_tolerance < 0.0) {
    std::snprintf(value, sizeof value, "%g", options.stamp_tolerance);
    throw config::ConfigError(std::string("--stamp-tolerance ") + value +
                              ": must be a finite number of seconds, 0 or more");
  }
  if (!(options.min_relations_used >= 0.0 && options.min_relations_used <= 1.0)) {
    std::snprintf(value, sizeof value, "%g", options.min_relations_used);
    throw config::ConfigError(std::string("--min-relations-used ") + value +
                              ": must be a fraction from 0 to 1");
  }
}

const core::PipelineEntry& findPipeline(const std::string& name) {
  try {
    return core::PipelineRegistry::instance().find(name);
  } catch (const config::ConfigError& e) {
    throw config::ConfigError("--pipeline " + name + ": " + e.what());
  }
}

// The pipeline's settings from its defaults, the --set overrides and --matcher, which comes
// last so that it wins over a --set of the same key.
std::shared_ptr<const core::PipelineSettings> readSettings(const core::PipelineEntry& entry,
                                                           const DatasetOptions& options) {
  std::vector<std::string> overrides = options.overrides;
  if (!options.matcher.empty()) overrides.push_back(matcherOverride(entry, options.matcher));
  const config::ConfigNode slam = config::ConfigNode::loadString("{}", "--set", overrides);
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

// Each scan's original stamp, in file order: the key of the relations.
std::vector<double> scanStamps(const core::CarmenLog& log) {
  std::vector<double> stamps;
  for (const core::CarmenMessage& m : log.messages) {
    if (m.kind == core::CarmenMessage::Kind::kLaser) stamps.push_back(m.time);
  }
  return stamps;
}

// Refuses a score that would stand on too few of the file's relations, before the pipeline
// spends minutes on the log.
void checkRelationsFit(const core::RelationMatch& match, const std::string& relations_path,
                       const DatasetOptions& options) {
  if (match.usedFraction() >= options.min_relations_used) return;
  char counts[64];
  std::snprintf(counts, sizeof counts, ": %zu of %zu relations name scans of ",
                match.matched.size(), match.in_file);
  char reasons[320];
  std::snprintf(reasons, sizeof reasons,
                " (%zu with a stamp no scan is within %g s of, %zu with a stamp two scans "
                "share); a score needs at least %g %% (--min-relations-used %g): relations of "
                "another log, or stamps further off than --stamp-tolerance?",
                match.unmatched, options.stamp_tolerance, match.ambiguous,
                100.0 * options.min_relations_used, options.min_relations_used);
  throw core::IoError(relations_path + counts + options.log_path + reasons);
}

// The log through the pipeline, one laser line at a time: the estimates with the original
// stamps, the map and what the pipeline reports.
void runPipeline(const core::PipelineEntry& entry, const core::PipelineSettings& settings,
                 const core::CarmenLog& log, const DatasetOptions& options, DatasetResult& result) {
  std::unique_ptr<core::SlamPipeline> pipeline;
  const bool uses_odometry = entry.inputs.used().contains(core::MessageKind::kOdometry);
  const double start = log.messages.front().monotonic_time;
  const double total = log.messages.back().monotonic_time - start;
  double next_progress = 1.0;
  std::vector<double> stamps;
  std::vector<core::PoseEstimate> online;
  for (const core::CarmenMessage& m : log.messages) {
    if (m.kind != core::CarmenMessage::Kind::kLaser) continue;
    // The map frame is the first odometry pose; the filters integrate the monotonic time
    // (Intel's stamps jitter backwards), the outputs keep the original stamps.
    if (!pipeline) pipeline = entry.create(settings, m.odometry, options.seed);
    if (uses_odometry)
      pipeline->add(core::OdometryReading{m.monotonic_time, m.odometry, std::nullopt});
    core::LidarScan scan = m.scan;
    scan.time = m.monotonic_time;
    online.push_back(pipeline->addScan(scan, m.odometry.between(m.laser)));
    stamps.push_back(m.time);
    if (options.progress && m.monotonic_time - start >= next_progress) {
      options.progress(m.monotonic_time - start, total);
      next_progress = std::floor(m.monotonic_time - start) + 1.0;
    }
  }
  pipeline->finish();
  if (options.progress) options.progress(total, total);
  const std::vector<core::PoseEstimate> final_poses = pipeline->trajectory();
  for (size_t i = 0; i < stamps.size(); ++i) {
    result.estimate.push_back(core::toPose3(final_poses.at(i).pose, stamps[i]));
    result.estimate_online.push_back(core::toPose3(online[i].pose, stamps[i]));
  }
  result.scans = static_cast<int>(stamps.size());
  result.map = pipeline->map();
  result.counters = pipeline->counters();
  result.files = pipeline->files();
  result.data_duration = total;
}

std::vector<core::Pose2> planar(const std::vector<core::StampedPose3>& poses) {
  std::vector<core::Pose2> out;
  out.reserve(poses.size());
  for (const core::StampedPose3& p : poses) out.push_back(core::toPose2(p));
  return out;
}

// The relations metric of the final trajectory, of the online poses and of the raw odometry.
void scoreRelations(const core::CarmenLog& log, DatasetResult& result) {
  const std::vector<core::MatchedRelation>& matched = result.relation_match->matched;
  std::vector<core::Pose2> odometry;
  for (const core::CarmenMessage& m : log.messages) {
    if (m.kind == core::CarmenMessage::Kind::kLaser) odometry.push_back(m.odometry);
  }
  result.relations = core::evaluateRelations(planar(result.estimate), matched);
  result.online_relations = core::evaluateRelations(planar(result.estimate_online), matched);
  result.odometry_relations = core::evaluateRelations(odometry, matched);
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
    j["relations_match"] = matchJson(*relation_match, options);
    j["relations"] = relationsJson(*relations, *relation_match);
    j["relations_online"] = relationsJson(*online_relations, *relation_match);
    j["relations_raw_odometry"] = relationsJson(*odometry_relations, *relation_match);
  }
  j["timing"] = timingJson(wall_time, data_duration, counters, "");
  return j;
}

std::string DatasetResult::relationsSummary(const DatasetOptions& options) const {
  if (!relation_match) return "";
  const core::RelationMatch& m = *relation_match;
  char text[256];
  std::snprintf(text, sizeof text,
                ": %zu of %zu used (%zu with a stamp no scan is within %g s of, %zu with a stamp "
                "two scans share; stamps up to %.6f s off)",
                m.matched.size(), m.in_file, m.unmatched, options.stamp_tolerance, m.ambiguous,
                m.max_offset);
  return relations_path + text;
}

DatasetResult runDataset(const DatasetOptions& options) {
  checkOptions(options);
  const core::PipelineEntry& entry = findPipeline(options.pipeline);
  checkInputs(entry, options.log_path);
  const std::shared_ptr<const core::PipelineSettings> settings = readSettings(entry, options);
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
  if (!relations.empty()) {
    result.relation_match =
        core::matchRelations(relations, scanStamps(log), options.stamp_tolerance);
    checkRelationsFit(*result.relation_match, result.relations_path, options);
  }
  runPipeline(entry, *settings, log, options, result);
  if (result.relation_match) scoreRelations(log, result);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

void writeDatasetOutputs(const std::string& dir, const DatasetOptions& options,
                         const DatasetResult& result) {
  const std::vector<Eigen::Vector3f> no_cloud;
  writeSlamOutputs(
      dir, {result.estimate, result.estimate_online, &result.map, nullptr, no_cloud, result.files});
  const nlohmann::ordered_json metrics = result.metricsJson(options);
  core::writeFileAtomically(dir + "/metrics.json", metrics.dump(2) + "\n");

  RunReportInput report;
  report.command = "dataset";
  report.title =
      std::filesystem::path(options.log_path).filename().string() + " through " + options.pipeline;
  report.estimate = result.estimate;
  report.estimate_online = result.estimate_online;
  report.map_png = core::encodeMapPng(result.map);
  report.metrics = metrics;
  report.metrics.erase("timing");  // the page stays the same bytes for the same inputs
  report.summary = "Log " + options.log_path + ", seed " + std::to_string(options.seed) + ". " +
                   (result.relation_match ? "Relations " + result.relationsSummary(options) + "."
                                          : "No relations scored (none given or beside the log).");
  core::writeFileAtomically(dir + "/report.html", runReportHtml(report));
}

}  // namespace slamsim::harness
