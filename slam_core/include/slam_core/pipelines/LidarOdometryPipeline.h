#pragma once

#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/pipelines/OdometryBufferingPipeline.h"
#include "slam_core/scan_matching/LidarOdometry.h"

namespace slamsim::core {

// `lidar_odom`: scan-to-local-map matching (LidarOdometry), predicted by the wheel odometry
// when there is any. Its poses are final when made, so the map grows scan by scan.
class LidarOdometryPipeline : public OdometryBufferingPipeline {
 public:
  LidarOdometryPipeline(const LidarOdometrySettings& settings, const Pose2& origin);

  std::vector<PoseEstimate> trajectory() const override { return trajectory_; }
  OccupancyRaster map() const override { return grid_.toRaster(); }
  std::vector<PipelineCounter> counters() const override;

 protected:
  OnlineEstimate consume(const ScanMessage& message) override;

 private:
  LidarOdometry odometry_matcher_;
  OccupancyGrid grid_;
  std::vector<PoseEstimate> trajectory_;
};

}  // namespace slamsim::core
