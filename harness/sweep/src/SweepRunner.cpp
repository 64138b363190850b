#include "harness/sweep/SweepRunner.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "slam_core/io/AtomicFile.h"

extern char** environ;

namespace slamsim::harness {
namespace fs = std::filesystem;
namespace {

volatile sig_atomic_t g_stop_signal = 0;

void onStopSignal(int signal) { g_stop_signal = signal; }

// SIGINT and SIGTERM stop the sweep between runs; the previous handlers come back after it.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    // An inherited SIGCHLD = SIG_IGN would reap the workers before waitpid could see them.
    struct sigaction child {};
    child.sa_handler = SIG_DFL;
    sigemptyset(&child.sa_mask);
    sigaction(SIGCHLD, &child, &old_child_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGCHLD, &old_child_, nullptr);
  }
  bool raised() const { return g_stop_signal != 0; }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_child_ {};
};

struct Worker {
  const PlannedRun* run = nullptr;
  std::string partial_log;
};

std::string partialLogPath(const SweepLayout& layout, const std::string& id) {
  return layout.dir + "/logs/" + id + ".log.partial-" + std::to_string(::getpid());
}

pid_t launch(const PlannedRun& run, const std::string& scenario, const SweepLayout& layout,
             const SweepOptions& options, const std::string& log) {
  std::vector<std::string> args = {
      options.executable,      "run", scenario, "--out", layout.runDir(run.id), "--seed",
      std::to_string(run.seed)};
  for (const std::string& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, options.executable.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) {
    errno = error;
    return -1;
  }
  return pid;
}

// The line that says why a run failed: its `error:` line, else its last line.
std::string failureMessage(const std::string& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  std::string error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.compare(0, 6, "error:") == 0) error = line;
  }
  if (!error.empty()) return error;
  return last.empty() ? "(no output)" : last;
}

std::string signalName(int signal) {
  const char* name = ::strsignal(signal);
  return "killed by signal " + std::to_string(signal) +
         (name ? std::string(" (") + name + ")" : "");
}

void writeFailure(const SweepLayout& layout, const RunFailure& f) {
  nlohmann::ordered_json j = {{"id", f.id}, {"exit_code", f.exit_code}, {"message", f.message}};
  core::writeFileAtomically(layout.failure(f.id), j.dump(2) + "\n");
}

// A run stopped before it finished leaves nothing: not the staging folder `slamsim run` had not
// committed, not the partial log.
void discardStopped(pid_t pid, const Worker& w, const SweepLayout& layout) {
  std::error_code ec;
  fs::remove_all(layout.runDir(w.run->id) + ".partial-" + std::to_string(pid), ec);
  fs::remove(w.partial_log, ec);
}

// A worker's exit: its log moves into place, then exit 0 or 1 with committed outputs is a
// finished run (1: an expectation failed, which is a result), anything else a failure.
void recordExit(const Worker& w, int status, const SweepLayout& layout, SweepExecution& result,
                ProgressMeter& progress) {
  std::error_code ec;
  fs::rename(w.partial_log, layout.log(w.run->id), ec);
  const bool exited = WIFEXITED(status);
  const int code = exited ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const std::string where = w.run->id + " (point " + std::to_string(w.run->point) + ", seed " +
                            std::to_string(w.run->seed) + ")";
  if (exited && (code == 0 || code == 1) && layout.finished(w.run->id)) {
    ++result.finished;
    fs::remove(layout.failure(w.run->id), ec);
    if (code == 1) progress.message("run " + where + ": an expectation failed (kept)");
    return;
  }
  RunFailure f{w.run->id, code,
               exited ? failureMessage(layout.log(w.run->id)) : signalName(WTERMSIG(status))};
  writeFailure(layout, f);
  progress.message("run " + where + " FAILED, exit " + std::to_string(code) + ": " + f.message +
                   " (log: " + layout.log(w.run->id) + ")");
  result.failures.push_back(f);
}

// Stops running workers after a stop signal; their runs are not finished.
void stopWorkers(std::map<pid_t, Worker>& workers, const SweepLayout& layout) {
  for (const auto& [pid, w] : workers) ::kill(pid, SIGTERM);
  for (const auto& [pid, w] : workers) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    discardStopped(pid, w, layout);
  }
  workers.clear();
}

}  // namespace

bool SweepLayout::finished(const std::string& id) const {
  std::error_code ec;
  return fs::is_regular_file(runDir(id) + "/metrics.json", ec);
}

SweepExecution executeSweep(const SweepPlan& plan, const SweepOptions& options,
                            ProgressMeter& progress) {
  const SweepLayout layout{options.out_dir};
  for (const char* sub : {"runs", "logs", "failed"}) fs::create_directories(layout.dir + "/" + sub);
  SweepExecution result;
  std::vector<const PlannedRun*> pending;
  for (const PlannedRun* run : shardRuns(plan, options.shard_index, options.shard_count)) {
    ++result.owned;
    if (layout.finished(run->id)) {
      ++result.skipped;
    } else {
      pending.push_back(run);
    }
  }
  const StopSignals stop;
  std::map<pid_t, Worker> workers;
  // Whatever ends the loop early (an exception included) stops and reaps the workers: no run
  // goes on writing into DIR after the sweep has given up on it.
  struct WorkerReaper {
    std::map<pid_t, Worker>& workers;
    const SweepLayout& layout;
    ~WorkerReaper() { stopWorkers(workers, layout); }
  } reaper{workers, layout};
  size_t next = 0;
  const auto report = [&] {
    const size_t done = result.skipped + result.finished + result.failures.size();
    progress.update(static_cast<double>(done), static_cast<double>(result.owned),
                    "runs" + (result.failures.empty()
                                  ? std::string()
                                  : ", " + std::to_string(result.failures.size()) + " failed"),
                    static_cast<double>(result.skipped));
  };
  report();
  while (next < pending.size() || !workers.empty()) {
    if (stop.raised()) {
      stopWorkers(workers, layout);
      result.interrupted = true;
      break;
    }
    while (next < pending.size() && workers.size() < static_cast<size_t>(options.jobs)) {
      const PlannedRun* run = pending[next++];
      Worker w{run, partialLogPath(layout, run->id)};
      const pid_t pid = launch(*run, plan.scenario, layout, options, w.partial_log);
      if (pid < 0) {
        // No process (too many on a shared node, no memory): a failed run, the others go on.
        RunFailure f{run->id, 127,
                     "cannot start " + options.executable + ": " + std::strerror(errno)};
        writeFailure(layout, f);
        progress.message("run " + run->id + " FAILED: " + f.message);
        result.failures.push_back(f);
        std::error_code ec;
        fs::remove(w.partial_log, ec);
        continue;
      }
      workers.emplace(pid, w);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      // Polling keeps a stop signal from waiting behind a long run.
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = workers.find(pid);
    if (it == workers.end()) continue;
    const Worker w = it->second;
    workers.erase(it);
    if (stop.raised() && !layout.finished(w.run->id)) {
      discardStopped(pid, w, layout);  // stopped by the sweep's own Ctrl-C: not a failure
      continue;
    }
    recordExit(w, status, layout, result, progress);
    report();
  }
  progress.finish();
  return result;
}

}  // namespace slamsim::harness
