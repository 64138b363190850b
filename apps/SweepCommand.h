#pragma once

#include <string>
#include <vector>

namespace slamsim::app {

// `slamsim sweep`: a study (or a scenario with --vary) run locally, as one shard, emitted as a
// Slurm array, or collected from a folder of finished shards.
struct SweepArgs {
  std::string target;  // study file or name; a scenario when --vary is given
  std::string out;
  std::string collect;  // --collect DIR
  std::vector<std::string> vary;
  std::vector<std::string> overrides;  // --set, on every run
  int seeds = 3;
  int jobs = 0;       // 0: the number of cores
  std::string shard;  // "K/N"
  bool emit_slurm = false;
  int shards = 0;  // for --emit-slurm; 0: one per run, at most 1000
};

// Exit codes: 0 every run finished, 1 some run failed or is missing, 2 bad input, 130
// interrupted (finished runs are kept; the same command resumes).
int sweepCommand(const SweepArgs& args);

}  // namespace slamsim::app
