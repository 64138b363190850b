#include "harness/outputs/OutputStaging.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "config/ConfigNode.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace fs = std::filesystem;
namespace {

// Staging folders of runs that were killed (SIGKILL, power loss) before they could clean up:
// `DIR.partial-<pid>` whose process no longer exists. They never became outputs; the next run
// into the same DIR removes them.
void removeAbandonedStaging(const std::string& out_dir) {
  const fs::path out(out_dir);
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string prefix = out.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    // Longer than any pid_t: std::stol would throw or the cast would wrap to another process.
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

OutputStaging::OutputStaging(std::string out_dir, bool replace_existing)
    : out_dir_(std::move(out_dir)), replace_existing_(replace_existing) {
  while (out_dir_.size() > 1 && out_dir_.back() == '/') out_dir_.pop_back();
  if (fs::exists(out_dir_) && !replace_existing_) {
    throw config::ConfigError("--out " + out_dir_ +
                              ": already exists; pass --force to replace it, or choose another");
  }
  removeAbandonedStaging(out_dir_);
  staging_ = out_dir_ + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw core::IoError("cannot create " + staging_ + ": " + ec.message());
}

OutputStaging::~OutputStaging() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void OutputStaging::commit() {
  if (!replace_existing_ && fs::exists(out_dir_)) {
    // Another run created it after the check at the start: without --force it is not ours.
    throw core::IoError("cannot move outputs into " + out_dir_ +
                        ": it appeared during the run; pass --force to replace it");
  }
  try {
    if (fs::exists(out_dir_)) {
      // --force: the old run moves aside first, so DIR is never a mix of two runs.
      const std::string old = out_dir_ + ".replaced-" + std::to_string(::getpid());
      fs::remove_all(old);
      fs::rename(out_dir_, old);
      std::error_code ec;
      fs::rename(staging_, out_dir_, ec);
      if (ec) {
        // A failed commit keeps the previous output where it was.
        fs::rename(old, out_dir_);
        throw fs::filesystem_error("cannot rename", staging_, out_dir_, ec);
      }
      fs::remove_all(old);
    } else {
      fs::rename(staging_, out_dir_);
    }
  } catch (const fs::filesystem_error& e) {
    throw core::IoError("cannot move outputs into " + out_dir_ + ": " + e.what());
  }
  committed_ = true;
}

}  // namespace slamsim::harness
