#include "SweepCommand.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "config/ConfigNode.h"
#include "harness/sweep/SlurmArray.h"
#include "harness/sweep/StudySpec.h"
#include "harness/sweep/SweepPlan.h"
#include "harness/sweep/SweepReport.h"
#include "harness/sweep/SweepRunner.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::app {
namespace fs = std::filesystem;
using config::ConfigError;
using harness::SweepLayout;
using harness::SweepPlan;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunsFailed = 1;
constexpr int kExitInterrupted = 130;
constexpr int kMaxArrayTasks = 1000;  // below Slurm's default MaxArraySize

std::string selfExecutable() { return fs::read_symlink("/proc/self/exe").string(); }

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal(); }

void parseShard(const std::string& text, int& index, int& count) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw ConfigError("--shard " + text + ": expected K/N, like 0/4");
  }
  if (count < 1 || index < 0 || index >= count) {
    throw ConfigError("--shard " + text + ": need 0 <= K < N");
  }
}

SweepPlan readManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": no sweep manifest here (is this a sweep's --out folder?)");
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path + ": not valid JSON: " + e.what());
  }
  return SweepPlan::fromJson(j, path);
}

bool sameRuns(const SweepPlan& a, const SweepPlan& b) {
  if (a.runs.size() != b.runs.size()) return false;
  for (size_t i = 0; i < a.runs.size(); ++i) {
    if (a.runs[i].id != b.runs[i].id) return false;
  }
  return true;
}

SweepPlan planFromArgs(const SweepArgs& args, const sim::ResourceLocator& resources) {
  if (!args.vary.empty()) {
    return harness::planSweep(
        harness::quickStudy(args.target, args.vary, args.seeds, resources, args.overrides),
        resources);
  }
  const std::string path = harness::resolveStudyPath(args.target, resources);
  if (fs::is_regular_file(path) && !harness::isStudyFile(path)) {
    throw ConfigError(path +
                      ": not a study file (it has no vary: section); to sweep a scenario, "
                      "give --vary key=v1,v2");
  }
  return harness::planSweep(harness::loadStudy(path, resources, args.overrides), resources);
}

// What the array tasks run: the same study or scenario and options, with absolute paths.
std::vector<std::string> shardArgs(const SweepArgs& args, const SweepPlan& plan,
                                   const sim::ResourceLocator& resources) {
  std::vector<std::string> out;
  if (args.vary.empty()) {
    out.push_back(absolute(harness::resolveStudyPath(args.target, resources)));
  } else {
    out.push_back(absolute(plan.scenario));
  }
  for (const std::string& o : args.overrides) {
    out.push_back("--set");
    out.push_back(o);
  }
  if (args.vary.empty()) return out;
  for (const std::string& v : args.vary) {
    out.push_back("--vary");
    out.push_back(v);
  }
  out.push_back("--seeds");
  out.push_back(std::to_string(args.seeds));
  return out;
}

// sbatch reads #SBATCH lines unquoted and expands % in --output.
void checkSlurmPath(const std::string& out) {
  if (absolute(out).find_first_of(" \t\n%'\"\\$`") != std::string::npos) {
    throw ConfigError("--out " + out +
                      ": --emit-slurm needs a folder path without spaces, quotes, $, ` or % "
                      "(sbatch reads it unquoted and expands %)");
  }
}

int emitSlurm(const SweepArgs& args, const SweepPlan& plan, const SweepLayout& layout,
              const sim::ResourceLocator& resources) {
  harness::SlurmArraySpec spec;
  // sbatch takes the name and the --output path unquoted: keep them to plain characters.
  spec.job_name = "slamsim-";
  for (char c : plan.name)
    spec.job_name +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  spec.out_dir = absolute(layout.dir);
  spec.executable = selfExecutable();
  spec.resources_root = absolute(resources.root());
  spec.sweep_args = shardArgs(args, plan, resources);
  const int most = static_cast<int>(std::min<size_t>(plan.runs.size(), kMaxArrayTasks));
  spec.shards = args.shards > 0 ? std::min(args.shards, most) : most;
  spec.cpus_per_task = 1;
  spec.runs = plan.runs.size();
  fs::create_directories(layout.dir + "/slurm");
  core::writeFileAtomically(layout.dir + "/slurm/sweep.sbatch", harness::slurmArrayScript(spec));
  std::printf("%s: %zu runs in %d array tasks\n", plan.name.c_str(), plan.runs.size(), spec.shards);
  std::printf("submit:  sbatch %s/slurm/sweep.sbatch\n", spec.out_dir.c_str());
  std::printf("collect: %s sweep --collect %s\n", spec.executable.c_str(), spec.out_dir.c_str());
  return kExitOk;
}

int reportResults(const SweepPlan& plan, const SweepLayout& layout) {
  const harness::SweepResults results = harness::writeSweepOutputs(plan, layout);
  const size_t finished = results.count(harness::RunState::kFinished);
  const size_t failed = results.count(harness::RunState::kFailed);
  const size_t missing = results.count(harness::RunState::kMissing);
  std::printf("%s: %zu runs, %zu finished, %zu failed, %zu not run\n", plan.name.c_str(),
              plan.runs.size(), finished, failed, missing);
  for (const harness::RunRecord& r : results.records) {
    if (r.state == harness::RunState::kFailed) {
      std::printf("  failed %s (point %zu, seed %llu), exit %d: %s\n", r.run->id.c_str(),
                  r.run->point, static_cast<unsigned long long>(r.run->seed), r.exit_code,
                  r.message.c_str());
    }
  }
  std::printf("outputs: %s/{results.csv,summary.csv,report.html,plots/,runs/}\n",
              layout.dir.c_str());
  return failed + missing == 0 ? kExitOk : kExitRunsFailed;
}

}  // namespace

int sweepCommand(const SweepArgs& args) {
  if (!args.collect.empty()) {
    const SweepLayout layout{args.collect};
    return reportResults(readManifest(layout.manifest()), layout);
  }
  if (args.target.empty()) throw ConfigError("sweep: give a study (or a scenario with --vary)");
  if (args.out.empty()) throw ConfigError("sweep: --out DIR is required");
  const sim::ResourceLocator resources;
  const SweepPlan plan = planFromArgs(args, resources);
  const SweepLayout layout{args.out};
  int shard_index = 0;
  int shard_count = 1;
  if (!args.shard.empty()) parseShard(args.shard, shard_index, shard_count);

  if (args.emit_slurm) checkSlurmPath(layout.dir);
  fs::create_directories(layout.dir);
  if (!args.shard.empty() && fs::exists(layout.manifest()) &&
      !sameRuns(readManifest(layout.manifest()), plan)) {
    throw ConfigError(layout.manifest() +
                      ": written for other runs than this study gives now (was the study "
                      "changed after --emit-slurm?); emit the array again");
  }
  // A shard leaves the manifest --emit-slurm wrote alone (many tasks start at once).
  if (args.shard.empty() || !fs::exists(layout.manifest())) {
    core::writeFileAtomically(layout.manifest(), plan.toJson().dump(1) + "\n");
  }
  if (args.emit_slurm) return emitSlurm(args, plan, layout, resources);

  harness::SweepOptions options;
  options.out_dir = layout.dir;
  options.jobs = args.jobs > 0
                     ? args.jobs
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.shard_index = shard_index;
  options.shard_count = shard_count;
  // The running binary itself, even if a rebuild replaces the file during the sweep: every run
  // of one sweep comes from the same build.
  options.executable = "/proc/self/exe";
  harness::ProgressMeter progress(stderr, ::isatty(STDERR_FILENO) != 0, 0.0);
  const harness::SweepExecution done = harness::executeSweep(plan, options, progress);
  if (done.interrupted) {
    std::fprintf(stderr,
                 "interrupted: %zu of %zu runs finished and kept; run the same command again "
                 "to resume\n",
                 done.skipped + done.finished, done.owned);
    return kExitInterrupted;
  }
  std::printf("%zu runs: %zu already finished, %zu ran, %zu failed (%d worker%s)\n", done.owned,
              done.skipped, done.finished, done.failures.size(), options.jobs,
              options.jobs == 1 ? "" : "s");
  if (!args.shard.empty()) return done.failures.empty() ? kExitOk : kExitRunsFailed;
  const int status = reportResults(plan, layout);
  return done.failures.empty() ? status : kExitRunsFailed;
}

}  // namespace slamsim::app
