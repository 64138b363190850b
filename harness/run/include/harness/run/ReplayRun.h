#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "harness/recording/SlamInputLog.h"
#include "harness/run/ScenarioRunner.h"
#include "sim/ResourceLocator.h"

namespace slamsim::harness {

// `slamsim replay DIR`: the SLAM inputs a run recorded (DIR/sensors/slam_inputs.bin, written
// by --record-sensors) handed to a pipeline again, in the same order, without physics: the
// recorded run's pipeline and settings by default, or another. A deterministic pipeline gives
// the live run's outputs byte for byte; another pipeline gives what its own live run on the
// same scenario and seed would have (the sensors do not depend on the pipeline).
struct ReplayOptions {
  std::string run_dir;
  std::string pipeline;                // empty: the recorded run's
  std::vector<std::string> overrides;  // the pipeline's slam: keys, "key=value"
  std::optional<std::uint64_t> seed;   // empty: the recorded run's
};

struct ReplayResult {
  RunResult result;  // the SLAM fields: estimates, their errors, the maps
  std::string pipeline;
  std::uint64_t seed = 0;
  nlohmann::ordered_json settings;  // the pipeline's effective slam: keys
  SlamInputCounts inputs;
  double wall_time = 0.0;
};

// Throws config::ConfigError for a directory that is no recorded run, an unknown pipeline, a
// bad setting, or a pipeline that needs a stream the recording lacks; core::IoError for a
// malformed recording.
ReplayResult runReplay(const ReplayOptions& options, const sim::ResourceLocator& resources);

// Writes estimate.tum, estimate_online.tum, the maps (map.pgm/map.yaml, map.png, overlay.png,
// map.pcd), the pipeline's own files, metrics.json and run.json into `dir`, each atomically,
// and gt.tum as the recorded run wrote it.
void writeReplayOutputs(const std::string& dir, const ReplayOptions& options,
                        const ReplayResult& replay);

}  // namespace slamsim::harness
