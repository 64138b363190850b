#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/io/CarmenLogWriter.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/messages/RgbdFrame.h"
#include "slam_core/messages/TotalStationObservation.h"
#include "slam_core/messages/WheelEncoderSample.h"

namespace slamsim::harness {

// Writes the sensor streams of one run into DIR/sensors/ as they arrive (docs/RECORDING.md):
// log.clf (CARMEN PARAM / ODOM / ROBOTLASER1 / TRUEPOS in time order), laser_beam_times.csv,
// imu.csv, encoders.csv, total_station.csv, lidar3d/NNNNNN.pcd with lidar3d.csv, depth/ and rgb/
// NNNNNN.png with rgbd.csv.
class SensorRecorder {
 public:
  explicit SensorRecorder(const std::string& sensors_dir);
  ~SensorRecorder();
  SensorRecorder(const SensorRecorder&) = delete;
  SensorRecorder& operator=(const SensorRecorder&) = delete;

  // Before any message, when a 2D lidar is recorded: its mount (the CARMEN log's PARAM lines)
  // and its scan duration (how long ODOM lines may wait for a scan stamped before them).
  void startLaser(const core::Pose2& mount, double scan_duration);
  void odometry(double time, const core::Pose2& odom, const core::Twist2& velocity);
  // A completed scan, the laser's mount and the true base pose at the scan's stamp; also its
  // beam times into laser_beam_times.csv.
  void laser(const core::LidarScan& scan, const core::Pose2& laser_in_base,
             const core::Pose2& truth);
  void imu(const core::ImuSample& sample);
  void encoders(const core::WheelEncoderSample& sample);
  void totalStation(const core::TotalStationObservation& o);
  void lidar3d(const core::PointCloud& cloud);
  void rgbd(const core::RgbdFrame& frame);
  // Flushes and closes every file; throws IoError when a write failed.
  void close();
  const std::string& directory() const { return dir_; }

 private:
  core::CarmenLogWriter& carmen();
  std::FILE* open(std::unique_ptr<std::FILE, int (*)(std::FILE*)>& file, const char* name,
                  const char* header);

  std::string dir_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> clf_{nullptr, &std::fclose};
  std::unique_ptr<core::CarmenLogWriter> carmen_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> beam_times_{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> imu_{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> encoders_{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> total_station_{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> lidar3d_index_{nullptr, &std::fclose};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> rgbd_index_{nullptr, &std::fclose};
  long long lidar3d_count_ = 0;
  long long rgbd_count_ = 0;
  bool failed_ = false;
};

}  // namespace slamsim::harness
