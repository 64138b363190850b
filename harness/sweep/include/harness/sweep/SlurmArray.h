#pragma once

#include <string>
#include <vector>

namespace slamsim::harness {

// An sbatch script for a sweep as a Slurm job array: task K of N runs
// `slamsim sweep ... --shard K/N` into the same DIR, so the cluster's shared file system is
// the only coupling between tasks; `slamsim sweep --collect DIR` merges them afterwards.
struct SlurmArraySpec {
  std::string job_name;
  std::string out_dir;                  // absolute
  std::string executable;               // absolute path of slamsim
  std::string resources_root;           // exported as SLAMSIM_ROOT for the tasks
  std::vector<std::string> sweep_args;  // what follows `slamsim sweep` (the study or
                                        // scenario and its --vary/--seeds), absolute paths
  int shards = 1;
  int cpus_per_task = 1;
  size_t runs = 0;
};

std::string slurmArrayScript(const SlurmArraySpec& spec);

// A word for a POSIX shell, single-quoted when it needs to be.
std::string shellQuote(const std::string& word);

}  // namespace slamsim::harness
