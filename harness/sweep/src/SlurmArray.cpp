#include "harness/sweep/SlurmArray.h"

namespace slamsim::harness {

std::string shellQuote(const std::string& word) {
  if (!word.empty() &&
      word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                             "_-./=:,+@%") == std::string::npos) {
    return word;
  }
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurmArrayScript(const SlurmArraySpec& spec) {
  const std::string n = std::to_string(spec.shards);
  std::string command = shellQuote(spec.executable) + " sweep";
  for (const std::string& a : spec.sweep_args) command += " " + shellQuote(a);
  command += " --out " + shellQuote(spec.out_dir) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
             "\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"";
  return "#!/bin/bash\n"
         "# slamsim sweep as a Slurm job array: " +
         n + " shards of " + std::to_string(spec.runs) +
         " runs. Each task writes only its own runs into the sweep folder.\n"
         "#   submit:  sbatch " +
         shellQuote(spec.out_dir + "/slurm/sweep.sbatch") +
         "\n"
         "#   then:    " +
         shellQuote(spec.executable) + " sweep --collect " + shellQuote(spec.out_dir) +
         "\n"
         "#SBATCH --job-name=" +
         spec.job_name +
         "\n"
         "#SBATCH --array=0-" +
         std::to_string(spec.shards - 1) +
         "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=" +
         std::to_string(spec.cpus_per_task) +
         "\n"
         "#SBATCH --output=" +
         spec.out_dir + "/slurm/shard-%a.out\n" +
         "set -euo pipefail\n"
         "export SLAMSIM_ROOT=" +
         shellQuote(spec.resources_root) + "\nexec " + command + "\n";
}

}  // namespace slamsim::harness
