#include "slam_core/pipelines/LidarOdometry.h"

#include <cmath>

namespace slamsim::core {

LidarOdometry::LidarOdometry(const LidarOdometrySettings& settings)
    : settings_(settings), map_(settings.key_scans, settings.voxel) {
  map_.setRevisitRadius(settings.revisit_radius);
}

std::vector<Eigen::Vector2d> LidarOdometry::scanPoints(const LidarScan& scan,
                                                       const std::optional<Twist2>& velocity,
                                                       const Pose2& laser_in_base) const {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  const bool deskew = velocity && scan.beam_time.size() == scan.ranges.size();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < settings_.range_min || r > settings_.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
    if (deskew && scan.beam_time[i] > 0.0) {
      // Sensor motion from beam 0 to beam i: the base's constant-velocity motion seen from the
      // laser, L^-1 * B(tau) * L.
      const double tau = scan.beam_time[i];
      const Pose2 base_motion{velocity->vx * tau, velocity->vy * tau, velocity->wz * tau};
      const Pose2 laser_motion =
          laser_in_base.inverse().compose(base_motion).compose(laser_in_base);
      const Pose2 moved = laser_motion.compose({p.x(), p.y(), 0.0});
      p = Eigen::Vector2d(moved.x, moved.y);
    }
    points.push_back(p);
  }
  return voxelDownsample(points, settings_.voxel);
}

Pose2 LidarOdometry::process(const LidarScan& scan, const std::optional<Pose2>& odometry,
                             const Pose2& laser_in_base,
                             const std::optional<Twist2>& base_velocity) {
  const std::vector<Eigen::Vector2d> points = scanPoints(scan, base_velocity, laser_in_base);
  if (initialised_ && odometry && last_odometry_) {
    pose_ = pose_.compose(last_odometry_->between(*odometry));
  }
  if (odometry) last_odometry_ = odometry;
  const auto toMap = [&](const Pose2& laser_pose) {
    std::vector<Eigen::Vector2d> world;
    world.reserve(points.size());
    const double c = std::cos(laser_pose.yaw), s = std::sin(laser_pose.yaw);
    for (const Eigen::Vector2d& p : points) {
      world.emplace_back(c * p.x() - s * p.y() + laser_pose.x,
                         s * p.x() + c * p.y() + laser_pose.y);
    }
    return world;
  };
  if (!initialised_) {
    initialised_ = true;
    map_.addKeyScan(toMap(pose_.compose(laser_in_base)), {pose_.x, pose_.y});
    last_key_ = pose_;
    return pose_;
  }
  const IcpResult match =
      matchPointToLine(points, map_, pose_.compose(laser_in_base), settings_.icp);
  if (match.ok) {
    pose_ = match.pose.compose(laser_in_base.inverse());
  } else {
    ++failed_;  // keep the odometry prediction
  }
  const Pose2 since_key = last_key_.between(pose_);
  if (std::hypot(since_key.x, since_key.y) > settings_.key_distance ||
      std::abs(since_key.yaw) > settings_.key_angle) {
    map_.addKeyScan(toMap(pose_.compose(laser_in_base)), {pose_.x, pose_.y});
    last_key_ = pose_;
  }
  return pose_;
}

}  // namespace slamsim::core
