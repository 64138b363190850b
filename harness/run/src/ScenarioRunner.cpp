#include "harness/run/ScenarioRunner.h"

#include "harness/faults/FaultReport.h"
#include "harness/outputs/ProcessUsage.h"
#include "harness/outputs/SlamOutputs.h"
#include "harness/report/RunReport.h"
#include "harness/run/LiveRun.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/TumTrajectory.h"

#ifndef SLAMSIM_VERSION
#define SLAMSIM_VERSION "unknown"
#endif
#ifndef SLAMSIM_GIT_REVISION
#define SLAMSIM_GIT_REVISION "unknown"
#endif

namespace slamsim::harness {

void evaluateExpectations(const ScenarioConfig& config, RunResult& result) {
  result.expectations = config.expect.evaluate(result);
}

RunResult runScenario(const ScenarioConfig& config, const RunOptions& options) {
  LiveRun run(config, options);
  const std::int64_t steps_per_report = std::max<std::int64_t>(1, run.stepsFor(1.0));
  while (!run.reachedEnd()) {
    run.advance(steps_per_report);
    if (options.progress) options.progress(run.time(), config.duration, run.wallTime());
  }
  RunResult result = run.finish();
  evaluateExpectations(config, result);
  result.wall_time = run.wallTime();
  return result;
}

nlohmann::ordered_json versionsJson() {
  return {{"slamsim", SLAMSIM_VERSION},
          {"git", SLAMSIM_GIT_REVISION},
          {"mujoco", mj_version()},
          {"compiler", __VERSION__}};
}

nlohmann::ordered_json runJson(const ScenarioConfig& config) {
  nlohmann::ordered_json j;
  j["scenario"] = config.source;
  j["seed"] = config.seed;
  j["config"] = config.toJson();
  j["versions"] = versionsJson();
  return j;
}

void writeRunOutputs(const std::string& dir, const ScenarioConfig& config,
                     const RunResult& result) {
  core::writeTum(dir + "/gt.tum", result.ground_truth);
  const nlohmann::ordered_json run = runJson(config);
  core::writeFileAtomically(dir + "/run.json", run.dump(2) + "\n");
  const nlohmann::ordered_json metrics = result.metricsJson();
  core::writeFileAtomically(dir + "/metrics.json", metrics.dump(2) + "\n");
  std::string overlay;
  if (config.slam) {
    overlay = writeSlamOutputs(
        dir,
        {result.estimate, result.estimate_online, result.map ? &*result.map : nullptr,
         result.floor_plan ? &*result.floor_plan : nullptr, result.map_cloud, result.slam_files});
  }
  RunReportInput report{
      config.name, result.ground_truth, result.estimate, result.estimate_online, overlay, metrics,
      run};
  report.metrics.erase("timing");  // the page stays the same bytes for the same run
  core::writeFileAtomically(dir + "/report.html", runReportHtml(report));
}

}  // namespace slamsim::harness
