#include "slam_core/pipelines/EkfOdometryPipeline.h"

namespace slamsim::core {

EkfOdometryPipeline::EkfOdometryPipeline(const EkfOdometrySettings& settings, const Pose2& origin)
    : ekf_(origin, settings) {}

OnlineEstimate EkfOdometryPipeline::consume(const OdometryReading& reading) {
  // The first reading only fixes where the increments start.
  if (last_odometry_) ekf_.addOdometry(last_odometry_->pose.between(reading.pose), reading.time);
  last_odometry_ = reading;
  return {};
}

OnlineEstimate EkfOdometryPipeline::consume(const ScanMessage& message) {
  const LidarScan& scan = message.scan;
  const Pose2& laser_in_base = message.laser_in_base;
  // The filter's time is the scan's last beam: the scan is de-skewed to it, and so are the
  // points the map receives.
  const std::optional<Twist2> velocity =
      last_odometry_ ? last_odometry_->velocity : std::optional<Twist2>();
  const Pose2 pose = ekf_.correct(scan, laser_in_base, velocity);
  grid_.insert(scan, pose.compose(laser_in_base));
  const double end = scan.time + (scan.beam_time.empty() ? 0.0 : scan.beam_time.back());
  trajectory_.push_back({end, pose});
  return trajectory_.back();
}

std::vector<PipelineCounter> EkfOdometryPipeline::counters() const {
  // Which model predicted at the end: what `auto` chose.
  const bool differential = ekf_.drive() == DriveKind::kDifferential;
  return {{"rejected_matches", static_cast<double>(ekf_.rejected())},
          {"differential_odometry", differential ? 1.0 : 0.0}};
}

}  // namespace slamsim::core
