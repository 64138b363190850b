#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// What a SLAM pipeline leaves in a run's directory, whichever runner ran it (a scenario, a
// replay, a CARMEN log).
struct SlamOutputs {
  const std::vector<core::StampedPose3>& estimate;         // the final trajectory
  const std::vector<core::StampedPose3>& estimate_online;  // each pose as it was given
  const core::OccupancyRaster* map = nullptr;              // none for a 3D pipeline
  const core::OccupancyRaster* floor_plan = nullptr;       // the world's, when it has one
  const std::vector<Eigen::Vector3f>& map_cloud;           // a 3D map's points
  const std::vector<core::PipelineFile>& files;            // the pipeline's own (graph.g2o)
};

// Writes estimate.tum and estimate_online.tum (TUM), with a map map.pgm/map.yaml (ROS
// map_server) and map.png, with a floor plan too overlay.png, with a 3D map map.pcd, and the
// pipeline's own files, each atomically. Returns overlay.png's bytes (empty without one), which
// a report shows.
std::string writeSlamOutputs(const std::string& dir, const SlamOutputs& outputs);

// metrics.json's figures of a pipeline's counters that do not depend on the wall clock.
nlohmann::ordered_json countersJson(const std::vector<core::PipelineCounter>& counters);

// metrics.json's "timing" object, the figures that depend on the machine: the wall time, the
// real-time factor when `data_duration` (simulated or logged seconds) is given, the process's
// CPU time and peak memory, and the pipeline's timing counters, each named `prefix` + name.
nlohmann::ordered_json timingJson(double wall_time, std::optional<double> data_duration,
                                  const std::vector<core::PipelineCounter>& counters,
                                  const std::string& prefix);

}  // namespace slamsim::harness
