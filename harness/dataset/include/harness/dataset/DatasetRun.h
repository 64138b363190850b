#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "slam_core/eval/RelationMatch.h"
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
  std::string matcher;                 // the pipeline's scan matcher; empty: its default
  std::uint64_t seed = 0;              // for pipelines that draw random numbers
  // How far (s) a relation's stamp may be from the scan stamp it names. The Freiburg relations
  // repeat the scans' stamps to the microsecond; a file written with fewer decimals moves them
  // by half its last digit at most (0.5 ms with three). Scans are mostly 0.07-0.2 s apart, so
  // 1 ms, far below half a gap, never reaches the next scan; where Intel has two scans under
  // 1 ms apart, the nearer wins, and the robot moves well under a millimetre in that time.
  double stamp_tolerance = 0.001;
  // A score from a small part of the file is refused (core::IoError before the pipeline runs):
  // a relations file of another log or with shifted stamps would otherwise score a handful of
  // relations, or none, and report a small error.
  double min_relations_used = 0.9;  // fraction of the file's relations
  // Called about once per second of data with the seconds done and the log's total, for a
  // progress display; nothing in the results depends on it.
  std::function<void(double done, double total)> progress;
};

struct DatasetResult {
  // One base pose per scan with the log's original stamps, in the frame of the log's first
  // odometry pose (so a replayed simulation log compares directly with its gt.tum).
  std::vector<core::StampedPose3> estimate;           // the final trajectory
  std::vector<core::StampedPose3> estimate_online;    // each pose as the pipeline gave it
  core::OccupancyRaster map;                          // rendered from the final trajectory
  std::string relations_path;                         // the relations that were scored, if any
  std::optional<core::RelationMatch> relation_match;  // which relations name scans of the log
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
  // "FILE: 2984 of 2984 used (0 with a stamp no scan is within 0.001 s of, ...)"; empty when
  // no relations were scored.
  std::string relationsSummary(const DatasetOptions& options) const;
};

// Throws core::IoError for unreadable or malformed logs and relations and for relations of
// which fewer than `min_relations_used` match the log's scans; config::ConfigError for an
// unknown pipeline, a bad setting or option, a --matcher for a pipeline without a scan-matcher
// setting, or a pipeline that needs a stream the log lacks.
DatasetResult runDataset(const DatasetOptions& options);

// Writes estimate.tum, estimate_online.tum, map.pgm/map.yaml, map.png, metrics.json,
// report.html and the pipeline's own files into `dir`, each atomically.
void writeDatasetOutputs(const std::string& dir, const DatasetOptions& options,
                         const DatasetResult& result);

}  // namespace slamsim::harness
