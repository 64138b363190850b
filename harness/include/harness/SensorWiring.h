#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>

#include "harness/FaultInjector.h"
#include "harness/SensorRecorder.h"
#include "sensors_sim/RayCaster.h"
#include "sim/Scene.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/messages/TotalStationObservation.h"
#include "slam_core/messages/WheelEncoderSample.h"

namespace slamsim::harness {

// What a sensor's registry entry sees of a scenario run when it takes part in it: the scene
// and the seed to build the sensor from, the lockstep clock to register its observer with, the
// recorder, and the run's own use of the measurements (wheel odometry, SLAM, scoring).
class SensorWiring {
 public:
  virtual ~SensorWiring() = default;

  virtual sim::Scene& scene() = 0;
  // The run's one ray caster (`sensors.raycaster`); sensors take copies, which share it.
  virtual const sensors::RayCaster& rays() = 0;
  virtual std::uint64_t seed() const = 0;
  virtual double physicsRate() const = 0;
  // Registers an observer that runs at `rate` after each physics step (LockstepScheduler).
  virtual void observe(const std::string& name, double rate, std::function<void(double)> fn) = 0;
  // Counts one message of a stream in metrics.json's `sensors`; `value` replaces the count.
  virtual void count(const std::string& stream) = 0;
  virtual void setCount(const std::string& stream, std::int64_t value) = 0;
  // Runs `fn` once the simulation has ended (final counters).
  virtual void atEnd(std::function<void()> fn) = 0;
  // The sensor recording, or null when the run does not record.
  virtual SensorRecorder* recorder() = 0;
  // The scenario's sensor faults, applied to each measurement before it is recorded or used.
  virtual FaultInjector& faults() = 0;

  // The run's use of the measurements, beyond recording them.
  virtual void wheelEncoders(double time, const core::WheelEncoderSample& sample) = 0;
  virtual void imu(const core::ImuSample& sample) = 0;
  // A 2D scan's first beam was measured in this step (its ground truth is taken now).
  virtual void scanStarts() = 0;
  virtual void scanCompleted(const core::LidarScan& scan, const core::Pose2& laser_in_base) = 0;
  // A 3D scan completed in this step, from a lidar at `sensor_in_base`.
  virtual void cloudCompleted(const core::PointCloud& cloud,
                              const Eigen::Isometry3d& sensor_in_base) = 0;
  // The total station sighted the robot's prism from a station at `station_position`.
  virtual void totalStation(const core::TotalStationObservation& o,
                            const Eigen::Vector3d& station_position) = 0;
  // The true base pose of the step that measured the current scan's first beam.
  virtual core::Pose2 truthAtScanStart() const = 0;
};

}  // namespace slamsim::harness
