#include "harness/recording/SensorRecorder.h"

#include <filesystem>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace {

constexpr const char* kClf = "log.clf";

}  // namespace

SensorRecorder::SensorRecorder(const std::string& sensors_dir) : dir_(sensors_dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw core::IoError("cannot create " + dir_ + ": " + ec.message());
  open(kClf,
       "# CARMEN log written by slamsim: ODOM (wheel odometry), ROBOTLASER1 (2D lidar; max "
       "range = no return), TRUEPOS (ground truth), in time order\n");
}

SensorRecorder::~SensorRecorder() = default;

std::FILE* SensorRecorder::open(const std::string& name, const char* header) {
  auto it = files_.find(name);
  if (it == files_.end()) {
    const std::string path = dir_ + "/" + name;
    File file(std::fopen(path.c_str(), "w"), &std::fclose);
    if (!file) throw core::IoError("cannot write " + path);
    failed_ |= std::fputs(header, file.get()) < 0;
    it = files_.emplace(name, std::move(file)).first;
  }
  return it->second.get();
}

void SensorRecorder::appendLine(const std::string& name, const char* header,
                                const std::string& line) {
  std::FILE* f = open(name, header);
  failed_ |= std::fputs(line.c_str(), f) < 0 || std::fputc('\n', f) == EOF;
}

long long SensorRecorder::nextIndex(const std::string& stream) { return next_index_[stream]++; }

void SensorRecorder::writeFile(const std::string& relative_path, const std::string& bytes) {
  const std::string folder = std::filesystem::path(relative_path).parent_path().string();
  if (!folder.empty() && !folders_[folder]) {
    std::filesystem::create_directories(dir_ + "/" + folder);
    folders_[folder] = true;
  }
  core::writeFileAtomically(dir_ + "/" + relative_path, bytes);
}

void SensorRecorder::writeClf(const std::string& line) {
  failed_ |= std::fputs(line.c_str(), files_.at(kClf).get()) < 0;
}

void SensorRecorder::startLaser(const core::Pose2& mount, double scan_duration) {
  carmen_ = std::make_unique<core::CarmenLogWriter>(
      [this](const std::string& line) { writeClf(line); }, scan_duration, mount);
}

core::CarmenLogWriter& SensorRecorder::carmen() {
  if (!carmen_) {  // no 2D lidar: odometry only, written at once
    carmen_ = std::make_unique<core::CarmenLogWriter>(
        [this](const std::string& line) { writeClf(line); }, 0.0, std::nullopt);
  }
  return *carmen_;
}

void SensorRecorder::close() {
  if (carmen_) carmen_->flush();
  for (auto& [name, file] : files_) {
    if (file) failed_ |= std::fclose(file.release()) != 0;
  }
  if (failed_) throw core::IoError("cannot write the sensor recording in " + dir_);
}

}  // namespace slamsim::harness
