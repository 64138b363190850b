#pragma once

#include <string>

#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"

namespace slamsim::app {

// What `slamsim run` and `slamsim view` print when a run ends: time and speed, the route, each
// expectation, the outputs written to `out`, and the SLAM figures.
void printRunSummary(const harness::ScenarioConfig& config, const harness::RunResult& result,
                     const std::string& out, bool record_sensors);

}  // namespace slamsim::app
