#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::harness {

// What a run's report.html shows: the trajectories, the map overlay and the metrics. The same
// page serves `slamsim run` and `slamsim dataset`, whose logs have no ground-truth path.
struct RunReportInput {
  std::string title;
  std::vector<core::StampedPose3> ground_truth;     // empty when there is none (a CARMEN log)
  std::vector<core::StampedPose3> estimate;         // the final trajectory
  std::vector<core::StampedPose3> estimate_online;  // the poses as the pipeline gave them
  std::string overlay_png;                          // empty when the world has no floor plan
  nlohmann::ordered_json metrics;                   // metrics.json without its timing
  nlohmann::ordered_json run;                       // run.json; null when there is none
  // These have initializers, so a brace list that stops at `run` is complete (-Wextra).
  std::string command = "run";  // the slamsim command: run, dataset
  std::string summary = "";     // the line under the heading; empty: run.json's scenario and seed
  std::string map_png = "";     // the estimated map, shown when there is no overlay
};

// Planar (x, y) position error of each estimate against the ground truth interpolated at its time
// (estimates outside the ground truth's span are left out): (time, error in m).
std::vector<std::pair<double, double>> positionErrorOverTime(
    const std::vector<core::StampedPose3>& ground_truth,
    const std::vector<core::StampedPose3>& estimate);

// A self-contained page: the trajectory plot (ground truth against both estimates, equal
// axes), the position error over time (with a ground truth), the overlay with its legend or
// else the map, the metrics as a table and run.json (when given). Holds nothing from the wall
// clock, so the same run gives the same bytes.
std::string runReportHtml(const RunReportInput& input);

}  // namespace slamsim::harness
