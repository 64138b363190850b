#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "harness/results/RunResult.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::harness {

// Runs simulation, sensors and the SLAM pipeline in lockstep for the scenario's duration.
RunResult runScenario(const ScenarioConfig& config, const RunOptions& options = {});

// Checks the scenario's expectations against a finished run's figures (RunResult::expectations).
void evaluateExpectations(const ScenarioConfig& config, RunResult& result);

// Writes gt.tum, run.json and metrics.json into `dir` (each file atomically), and with SLAM
// estimate.tum, estimate_online.tum, map.pgm/map.yaml (ROS map_server), map.png, overlay.png
// and the pipeline's own files (graph.g2o).
void writeRunOutputs(const std::string& dir, const ScenarioConfig& config, const RunResult& result);

// The versions of this binary and its libraries, as run.json gives them.
nlohmann::ordered_json versionsJson();

// run.json content: effective configuration, seed and versions.
nlohmann::ordered_json runJson(const ScenarioConfig& config);

}  // namespace slamsim::harness
