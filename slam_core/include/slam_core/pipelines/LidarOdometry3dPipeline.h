#pragma once

#include <optional>

#include "slam_core/lidar3d/LidarOdometry3d.h"
#include "slam_core/pipelines/OdometryBufferingPipeline.h"

namespace slamsim::core {

// The wheel odometry at `time` (a cloud's last instant) from the newest reading at or before
// it, carried forward at its velocity; nothing when there is no reading yet.
std::optional<LidarOdometry3d::WheelOdometry> wheelOdometryAt(
    const std::optional<OdometryReading>& reading, double time);

// `lidar_odom_3d`: 3D scan-to-local-map odometry (LidarOdometry3d), one pose per 3D scan, and
// the run's 3D map. Its planar trajectory (x, y, yaw) is scored like any 2D pipeline's.
class LidarOdometry3dPipeline : public OdometryBufferingPipeline {
 public:
  LidarOdometry3dPipeline(const LidarOdometry3dSettings& settings, const Pose2& origin);

  void setStart3d(const Eigen::Isometry3d& base_at_start) override;
  std::vector<PoseEstimate> trajectory() const override;
  std::vector<StampedPose3> trajectory3d() const override { return trajectory_; }
  OccupancyRaster map() const override { return {}; }
  std::vector<Eigen::Vector3f> mapCloud() const override;
  std::vector<PipelineCounter> counters() const override;

 protected:
  OnlineEstimate consume(const CloudMessage& message) override;

 private:
  // The wheel odometry at the cloud's last instant, when the pipeline has any and uses it.
  std::optional<LidarOdometry3d::WheelOdometry> wheelsAt(const PointCloud& cloud) const;
  LidarOdometry3dSettings settings_;
  Eigen::Isometry3d start_;
  std::optional<LidarOdometry3d> odometry_;
  std::vector<StampedPose3> trajectory_;
};

}  // namespace slamsim::core
