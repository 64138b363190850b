#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/io/CarmenLogWriter.h"

namespace slamsim::harness {

// The sensor streams of one run, written into DIR/sensors/ as they arrive (docs/RECORDING.md).
// It knows no sensor: each writes its own format through it (harness/recording/SensorRecords.h
// for the shipped ones) as lines of a named CSV file, as numbered files in a folder, or as
// lines of the CARMEN log that the wheel odometry and the 2D lidar share. Files are created on
// first use, so a recording holds the streams of its enabled sensors only, plus log.clf.
class SensorRecorder {
 public:
  explicit SensorRecorder(const std::string& sensors_dir);
  ~SensorRecorder();
  SensorRecorder(const SensorRecorder&) = delete;
  SensorRecorder& operator=(const SensorRecorder&) = delete;

  // Appends `line` (with its newline) to the file `name`, whose first line is `header`.
  void appendLine(const std::string& name, const char* header, const std::string& line);
  // The index of the next file of `stream`, from 0: numbers a stream that writes one file per
  // record (lidar3d/000012.pcd).
  long long nextIndex(const std::string& stream);
  // Writes one file of the recording atomically, creating its folder on first use.
  void writeFile(const std::string& relative_path, const std::string& bytes);

  // Before any message, when a 2D lidar is recorded: its mount (the CARMEN log's PARAM lines)
  // and its scan duration (how long ODOM lines may wait for a scan stamped before them).
  void startLaser(const core::Pose2& mount, double scan_duration);
  // log.clf, CARMEN PARAM / ODOM / ROBOTLASER1 / TRUEPOS in time order; without a 2D lidar its
  // ODOM lines are written at once.
  core::CarmenLogWriter& carmen();

  // Flushes and closes every file; throws IoError when a write failed.
  void close();
  const std::string& directory() const { return dir_; }

 private:
  using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;
  std::FILE* open(const std::string& name, const char* header);
  void writeClf(const std::string& line);

  std::string dir_;
  std::unique_ptr<core::CarmenLogWriter> carmen_;
  std::map<std::string, File> files_;
  std::map<std::string, long long> next_index_;
  std::map<std::string, bool> folders_;
  bool failed_ = false;
};

}  // namespace slamsim::harness
