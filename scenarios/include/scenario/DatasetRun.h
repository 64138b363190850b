#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::scenario {

// `slamsim dataset`: a recorded CARMEN log through a SLAM pipeline, without physics.
struct DatasetOptions {
  std::string log_path;        // .clf or .clf.bz2 (also the log.clf of --record-sensors)
  std::string relations_path;  // optional ground-truth relations
  std::string pipeline = "lidar_odom";
  std::string matcher = "icp";  // icp | correlative (correlative search, then ICP)
};

struct DatasetResult {
  std::vector<core::StampedPose3> estimate;  // one base pose per processed scan, original stamps
  core::OccupancyRaster map;                 // occupancy grid built along the estimate
  std::optional<core::RelationsResult> relations;
  std::optional<core::RelationsResult> odometry_relations;  // raw odometry, for reference
  int scans = 0;
  int failed_matches = 0;
  double no_return_range = 0.0;
  double data_duration = 0.0;  // s, last minus first stamp
  double wall_time = 0.0;

  nlohmann::ordered_json metricsJson(const DatasetOptions& options) const;
};

// Pipelines `slamsim dataset` accepts.
const std::vector<std::string>& datasetPipelines();

// Throws core::IoError for unreadable or malformed logs and relations, core::ConfigError for an
// unknown pipeline.
DatasetResult runDataset(const DatasetOptions& options);

}  // namespace slamsim::scenario
