#pragma once

#include <string>
#include <vector>

#include "harness/report/ProgressMeter.h"
#include "harness/sweep/SweepPlan.h"

namespace slamsim::harness {

// Where a sweep keeps things under DIR. Each file is written whole (temp + rename) or by a run
// that stages its own outputs, so an interrupted sweep leaves finished runs and nothing
// half-written.
struct SweepLayout {
  std::string dir;

  std::string manifest() const { return dir + "/sweep.json"; }
  std::string runDir(const std::string& id) const { return dir + "/runs/" + id; }
  std::string log(const std::string& id) const { return dir + "/logs/" + id + ".log"; }
  // Written when a run fails, removed when it later finishes.
  std::string failure(const std::string& id) const { return dir + "/failed/" + id + ".json"; }
  // A run is finished when its outputs were committed: runs/<id>/metrics.json exists.
  bool finished(const std::string& id) const;
};

struct RunFailure {
  std::string id;
  int exit_code = 0;  // the run's exit code, or 128 + signal when it was killed
  std::string message;
};

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;  // worker processes
  int shard_index = 0;
  int shard_count = 1;
  std::string executable;  // the slamsim binary each run executes
};

struct SweepExecution {
  size_t owned = 0;    // runs of this shard
  size_t skipped = 0;  // already finished before this call
  size_t finished = 0;
  std::vector<RunFailure> failures;
  bool interrupted = false;  // SIGINT or SIGTERM: running runs were stopped and cleaned up
};

// Runs every unfinished run of the shard as `slamsim run` in up to `jobs` worker processes,
// each into DIR/runs/<id>/ with its stdout and stderr in DIR/logs/<id>.log. A run that exits 0
// or 1 (an expectation failed) is finished; any other exit or a signal is a failure, recorded
// with its message, and the others go on. On SIGINT/SIGTERM no new run starts, running ones
// are stopped and their partial outputs removed.
SweepExecution executeSweep(const SweepPlan& plan, const SweepOptions& options,
                            ProgressMeter& progress);

}  // namespace slamsim::harness
