#include "harness/OutputStaging.h"

#include <unistd.h>

#include <filesystem>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace fs = std::filesystem;

OutputStaging::OutputStaging(std::string out_dir) : out_dir_(std::move(out_dir)) {
  while (out_dir_.size() > 1 && out_dir_.back() == '/') out_dir_.pop_back();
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
  try {
    if (!fs::exists(out_dir_)) {
      fs::rename(staging_, out_dir_);
    } else {
      for (const auto& entry : fs::directory_iterator(staging_)) {
        const fs::path target = fs::path(out_dir_) / entry.path().filename();
        if (fs::is_directory(target) && entry.is_directory()) fs::remove_all(target);
        fs::rename(entry.path(), target);
      }
      fs::remove_all(staging_);
    }
  } catch (const fs::filesystem_error& e) {
    throw core::IoError("cannot move outputs into " + out_dir_ + ": " + e.what());
  }
  committed_ = true;
}

}  // namespace slamsim::harness
