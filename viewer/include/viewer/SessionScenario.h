#pragma once

#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"
#include "sim/TwistSchedule.h"

namespace slamsim::viewer {

// A hand-driven session, written as a scenario that `slamsim run` replays to the same outputs:
// the scenario the session ran (its `--set` overrides applied, every other key as it was), its
// duration the session's length, driven by the commands the session took up at their control
// ticks. Its expectations are the session's own figures with a margin, so a change that makes
// the pipeline worse on this drive fails it:
//   ate_rmse_max = max(1.25 ATE, ATE + 5 mm), map_iou_min = 0.9 IoU, ate_3d_rmse_max like ATE.
// A route the robot followed before the first command stays (the replay follows it as far);
// a session driven from its first tick needs none, and its route expectations are dropped.
struct Session {
  const config::ConfigNode* scenario = nullptr;  // the loaded file, overrides applied
  const harness::ScenarioConfig* config = nullptr;
  double duration = 0.0;  // s simulated when the session ended
  std::vector<sim::TimedTwist> commands;
  const harness::RunResult* result = nullptr;  // its scores, for the expectations
};

std::string sessionScenarioYaml(const Session& session);

// The shortest decimal text that reads back as exactly `v` (up to 17 significant digits).
std::string exactNumber(double v);

}  // namespace slamsim::viewer
