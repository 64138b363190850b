#include "slam_core/pipelines/LidarOdometryPipeline.h"

namespace slamsim::core {

LidarOdometryPipeline::LidarOdometryPipeline(const LidarOdometrySettings& settings,
                                             const Pose2& origin)
    : odometry_matcher_(settings) {
  odometry_matcher_.setInitialPose(origin);
}

OnlineEstimate LidarOdometryPipeline::consume(const ScanMessage& message) {
  const LidarScan& scan = message.scan;
  const Pose2& laser_in_base = message.laser_in_base;
  // The odometry of the scan's first beam, the instant its points are de-skewed to.
  const std::optional<OdometryReading> odometry = odometryAtOrBefore(scan.time);
  const Pose2 pose = odometry_matcher_.process(
      scan, odometry ? std::optional<Pose2>(odometry->pose) : std::nullopt, laser_in_base,
      odometry ? odometry->velocity : std::nullopt);
  grid_.insert(scan, pose.compose(laser_in_base));
  trajectory_.push_back({scan.time, pose});
  return trajectory_.back();
}

std::vector<PipelineCounter> LidarOdometryPipeline::counters() const {
  const LidarOdometry& lo = odometry_matcher_;
  return {{"failed_matches", static_cast<double>(lo.failedMatches())},
          {"refused_matches", static_cast<double>(lo.refusedMatches())},
          {"recovered_matches", static_cast<double>(lo.recoveredMatches())},
          {"stale_odometry_readings", static_cast<double>(lo.motionPrior().staleReadings())},
          {"rejected_odometry_readings", static_cast<double>(lo.motionPrior().rejectedReadings())},
          {"moving_scan_points", static_cast<double>(lo.movingScanPoints())},
          {"removed_map_points", static_cast<double>(lo.removedMapPoints())}};
}

}  // namespace slamsim::core
