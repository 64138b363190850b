#include "slam_core/scan_matching/LidarOdometry.h"

#include <cmath>

namespace slamsim::core {

LidarOdometry::LidarOdometry(const LidarOdometrySettings& settings)
    : settings_(settings),
      map_(settings.key_scans, settings.voxel),
      correlative_(settings.correlative) {}

std::vector<Eigen::Vector2d> LidarOdometry::scanPoints(const LidarScan& scan,
                                                       const std::optional<Twist2>& velocity,
                                                       const Pose2& laser_in_base,
                                                       double reference) const {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  const bool deskew = velocity && scan.beam_time.size() == scan.ranges.size();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < settings_.range_min || r > settings_.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
    if (deskew && scan.beam_time[i] != reference) {
      // Sensor motion from the reference time to beam i: the base's constant-velocity motion
      // seen from the laser, L^-1 * B(tau) * L.
      const double tau = scan.beam_time[i] - reference;
      const Pose2 laser_motion = sensorMotion(*velocity, tau, laser_in_base);
      const Pose2 moved = laser_motion.compose({p.x(), p.y(), 0.0});
      p = Eigen::Vector2d(moved.x, moved.y);
    }
    points.push_back(p);
  }
  return voxelDownsample(points, settings_.voxel);
}

void LidarOdometry::addKey(const std::vector<Eigen::Vector2d>& points, const Pose2& base_pose,
                           const Pose2& laser_in_base) {
  const Pose2 laser = base_pose.compose(laser_in_base);
  std::vector<Eigen::Vector2d> world;
  world.reserve(points.size());
  const double c = std::cos(laser.yaw), s = std::sin(laser.yaw);
  for (const Eigen::Vector2d& p : points) {
    world.emplace_back(c * p.x() - s * p.y() + laser.x, s * p.x() + c * p.y() + laser.y);
  }
  map_.addKeyScan(std::move(world));
  correlative_stale_ = true;
  last_key_ = base_pose;
}

IcpResult LidarOdometry::match(const LidarScan& scan, const Pose2& predicted_base,
                               const Pose2& laser_in_base,
                               const std::optional<Twist2>& base_velocity, double reference) {
  pending_points_ = scanPoints(scan, base_velocity, laser_in_base, reference);
  IcpResult result;
  result.pose = predicted_base;
  if (!initialised_) {
    result.ok = false;
    return result;
  }
  Pose2 guess = predicted_base.compose(laser_in_base);
  if (settings_.matcher == LidarOdometrySettings::Matcher::kCorrelativeIcp) {
    if (correlative_stale_) {
      correlative_.setMap(map_);
      correlative_stale_ = false;
    }
    guess = correlative_.match(pending_points_, guess);
  }
  result = matchPointToLine(pending_points_, map_, guess, settings_.icp);
  const Pose2 laser = result.pose;
  result.pose = laser.compose(laser_in_base.inverse());
  if (!result.ok) ++failed_;
  return result;
}

void LidarOdometry::commit(const Pose2& base_pose, const Pose2& laser_in_base) {
  pose_ = base_pose;
  if (!initialised_) {
    initialised_ = true;
    addKey(pending_points_, pose_, laser_in_base);
    return;
  }
  const Pose2 since_key = last_key_.between(pose_);
  if (std::hypot(since_key.x, since_key.y) > settings_.key_distance ||
      std::abs(since_key.yaw) > settings_.key_angle) {
    addKey(pending_points_, pose_, laser_in_base);
  }
}

Pose2 LidarOdometry::process(const LidarScan& scan, const std::optional<Pose2>& odometry,
                             const Pose2& laser_in_base,
                             const std::optional<Twist2>& base_velocity) {
  Pose2 predicted = pose_;
  if (initialised_ && odometry && last_odometry_) {
    predicted = pose_.compose(last_odometry_->between(*odometry));
  }
  if (odometry) last_odometry_ = odometry;
  const IcpResult result = match(scan, predicted, laser_in_base, base_velocity);
  commit(result.ok ? result.pose : predicted, laser_in_base);
  return pose_;
}

}  // namespace slamsim::core
