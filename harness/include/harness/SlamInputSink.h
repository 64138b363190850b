#pragma once

#include <Eigen/Geometry>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// What the SLAM side of a run receives, in the order it receives it: each message as the
// pipeline is handed it (after transport faults), and the ground truth each scan and 3D scan
// is scored against. A run feeds it from the simulation; a recording of it (SlamInputLog) feeds
// a replay the same calls in the same order.
class SlamInputSink {
 public:
  virtual ~SlamInputSink() = default;

  // The robot's base pose at the start, in the world (3D pipelines start their map there).
  virtual void start3d(const Eigen::Isometry3d& base_at_start) = 0;
  virtual void odometry(const core::OdometryReading& reading) = 0;
  virtual void imu(const core::ImuSample& sample) = 0;
  // A 2D scan was completed: the true base poses at its first and its last beam.
  virtual void scanTruth(double start, const core::Pose2& at_start, double end,
                         const core::Pose2& at_end) = 0;
  // A 2D scan reaches the pipeline, with the true base pose at its first beam.
  virtual void scan(const core::LidarScan& scan, const core::Pose2& laser_in_base,
                    const core::Pose2& truth_at_start) = 0;
  // A 3D scan reaches the pipeline, with the true base pose of the step that completed it.
  virtual void cloud(const core::PointCloud& cloud, const Eigen::Isometry3d& sensor_in_base,
                     const core::StampedPose3& truth, const core::Pose2& truth2d) = 0;
};

}  // namespace slamsim::harness
