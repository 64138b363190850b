#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// `slamsim dataset`: a recorded CARMEN log through any registered SLAM pipeline, without
// physics. Depends on slam_core only.
struct DatasetOptions {
  std::string log_path;        // .clf or .clf.bz2 (also the log.clf of --record-sensors)
  std::string relations_path;  // ground-truth relations; empty: LOG's stem + .relations if any
  std::string pipeline = "lidar_odom";
  std::vector<std::string> overrides;  // the pipeline's slam: keys, "key=value"
  std::uint64_t seed = 0;              // for pipelines that draw random numbers
};

struct DatasetResult {
  // One base pose per scan with the log's original stamps, in the frame of the log's first
  // odometry pose (so a replayed simulation log compares directly with its gt.tum).
  std::vector<core::StampedPose3> estimate;         // the final trajectory
  std::vector<core::StampedPose3> estimate_online;  // each pose as the pipeline gave it
  core::OccupancyRaster map;                        // rendered from the final trajectory
  std::string relations_path;                       // the relations that were scored, if any
  std::optional<core::RelationsResult> relations;
  std::optional<core::RelationsResult> online_relations;
  std::optional<core::RelationsResult> odometry_relations;  // raw odometry, for reference
  std::vector<core::PipelineCounter> counters;
  std::vector<core::PipelineFile> files;
  nlohmann::ordered_json settings;  // the pipeline's effective slam: keys
  int scans = 0;
  double no_return_range = 0.0;
  double data_duration = 0.0;  // s, last minus first stamp
  double wall_time = 0.0;

  nlohmann::ordered_json metricsJson(const DatasetOptions& options) const;
};

// Throws core::IoError for unreadable or malformed logs and relations, config::ConfigError for
// an unknown pipeline, a bad setting, or a pipeline that needs a stream the log lacks.
DatasetResult runDataset(const DatasetOptions& options);

// Writes estimate.tum, estimate_online.tum, map.pgm/map.yaml, map.png, metrics.json and the
// pipeline's own files into `dir`, each atomically.
void writeDatasetOutputs(const std::string& dir, const DatasetOptions& options,
                         const DatasetResult& result);

}  // namespace slamsim::harness
