#include "slam_core/pipelines/LidarOdometry3dPipeline.h"

#include <algorithm>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {

std::optional<LidarOdometry3d::WheelOdometry> wheelOdometryAt(
    const std::optional<OdometryReading>& reading, double time) {
  if (!reading) return std::nullopt;
  LidarOdometry3d::WheelOdometry wheels{reading->pose, reading->velocity};
  // Carried forward at its velocity to the scan's last instant (encoders tick at their own
  // rate, so the newest reading is up to one period old).
  if (reading->velocity) {
    const double dt = time - reading->time;
    const Twist2& v = *reading->velocity;
    wheels.pose = reading->pose.compose({v.vx * dt, v.vy * dt, v.wz * dt});
  }
  return wheels;
}

LidarOdometry3dPipeline::LidarOdometry3dPipeline(const LidarOdometry3dSettings& settings,
                                                 const Pose2& origin)
    : settings_(settings), start_(Eigen::Isometry3d::Identity()) {
  start_.translation() = Eigen::Vector3d(origin.x, origin.y, 0.0);
  start_.linear() = Eigen::AngleAxisd(origin.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void LidarOdometry3dPipeline::setStart3d(const Eigen::Isometry3d& base_at_start) {
  start_ = base_at_start;
}

std::optional<LidarOdometry3d::WheelOdometry> LidarOdometry3dPipeline::wheelsAt(
    const PointCloud& cloud) const {
  if (!settings_.wheel_odometry) return std::nullopt;
  const double time = LidarOdometry3d::scanEnd(cloud);
  return wheelOdometryAt(odometryAtOrBefore(time), time);
}

OnlineEstimate LidarOdometry3dPipeline::consume(const CloudMessage& message) {
  const PointCloud& cloud = message.cloud;
  const Eigen::Isometry3d& sensor_in_base = message.sensor_in_base;
  if (!odometry_) odometry_.emplace(settings_, start_);
  const LidarOdometry3d::Registration r =
      odometry_->process(cloud, sensor_in_base, wheelsAt(cloud));
  StampedPose3 pose;
  pose.time = r.time;
  pose.position = r.pose.translation();
  pose.orientation = Eigen::Quaterniond(r.pose.rotation());
  trajectory_.push_back(pose);
  return pose;
}

std::vector<PoseEstimate> LidarOdometry3dPipeline::trajectory() const {
  std::vector<PoseEstimate> out;
  out.reserve(trajectory_.size());
  for (const StampedPose3& p : trajectory_) out.push_back({p.time, toPose2(p)});
  return out;
}

std::vector<Eigen::Vector3f> LidarOdometry3dPipeline::mapCloud() const {
  return odometry_ ? odometry_->map().centroids() : std::vector<Eigen::Vector3f>{};
}

std::vector<PipelineCounter> LidarOdometry3dPipeline::counters() const {
  if (!odometry_) return {};
  return {{"unconverged_registrations", static_cast<double>(odometry_->unconvergedRegistrations())},
          {"mean_icp_iterations", odometry_->meanIterations()},  // per scan, both passes
          {"final_sigma_m", odometry_->sigma()},
          {"local_map_voxels", static_cast<double>(odometry_->localMap().voxelCount())},
          {"map_points", static_cast<double>(odometry_->map().size())}};
}

}  // namespace slamsim::core
