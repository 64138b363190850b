#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "harness/faults/FaultReport.h"
#include "slam_core/eval/CloudDistance.h"
#include "slam_core/eval/LoopClosureLabels.h"
#include "slam_core/eval/Trajectory3dMetrics.h"
#include "slam_core/eval/TrajectoryMetrics.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

struct ExpectationResult {
  std::string key;
  double value = 0.0;
  double threshold = 0.0;
  bool passed = false;
};

// Everything one run produced, before it is written anywhere.
struct RunResult {
  std::vector<core::StampedPose3> ground_truth;
  std::int64_t physics_steps = 0;
  double sim_duration = 0.0;
  double route_length = 0.0;
  bool route_completed = false;
  double route_completion_time = -1.0;  // s, negative when not reached
  double route_end_error = 0.0;         // m, final position vs route goal
  bool has_route = true;                // false for a scenario driven by commands alone
  std::int64_t drive_commands = 0;      // the scenario's drive.commands
  std::vector<ExpectationResult> expectations;
  std::map<std::string, std::int64_t> sensor_counts;
  // SLAM (when slam.pipeline is set): one estimate per 2D scan, its errors and its map.
  std::vector<core::StampedPose3> estimate;         // the final trajectory
  std::vector<core::StampedPose3> estimate_online;  // each pose as the pipeline gave it
  std::optional<core::TrajectoryErrors> trajectory_errors;
  std::optional<core::TrajectoryErrors> online_errors;
  std::vector<core::PipelineCounter> slam_counters;
  std::vector<core::PipelineFile> slam_files;
  std::optional<core::LoopClosureLabels> loop_closures;  // labelled from ground truth
  std::optional<core::OccupancyRaster> map;
  std::optional<core::OccupancyRaster> floor_plan;  // the world's ground truth, when it has one
  std::optional<core::MapAgreement> map_agreement;
  // 3D pipelines: errors of the 3D trajectory against the true base pose of the step each 3D
  // scan completed in, the 3D map, and its distance to a cloud sampled from the world.
  std::optional<core::Trajectory3dErrors> trajectory3d_errors;
  std::optional<core::Trajectory3dErrors> online3d_errors;
  std::vector<Eigen::Vector3f> map_cloud;
  std::optional<core::CloudDistances> map_cloud_distance;
  std::vector<FaultOutcome> faults;  // one per fault of the scenario, in its order
  double wall_time = 0.0;  // s, measured only for reporting; never feeds back into the run

  bool allExpectationsPassed() const;
  // metrics.json content. Everything but the "timing" object is deterministic.
  nlohmann::ordered_json metricsJson() const;
};

// Called every simulated second with (simulated time, duration, wall seconds so far).
using ProgressCallback = std::function<void(double, double, double)>;

struct RunOptions {
  ProgressCallback progress;
  std::string record_dir;  // when set, sensor streams are recorded there (SensorRecorder)
  bool live_view = false;  // keep the latest measurements for a window (LiveRun::measurements)
};

}  // namespace slamsim::harness
