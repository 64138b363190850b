#include "slam_core/scan_matching/LidarOdometry.h"

#include <algorithm>
#include <cmath>

namespace slamsim::core {

LidarOdometry::LidarOdometry(const LidarOdometrySettings& settings)
    : settings_(settings),
      map_(settings.key_scans, settings.voxel),
      correlative_(settings.correlative),
      prior_(settings.motion_prior),
      free_space_(settings.free_space_scans, settings.free_space_margin,
                  settings.free_space_margin_per_m) {}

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
  // The points are still in beam order here, which tells a sparsely sampled wall from a feature.
  map_.addKeyScan(std::move(world), settings_.skip_sparse_surface_samples
                                        ? sparseSurfaceSamples(points)
                                        : std::vector<bool>{});
  correlative_stale_ = true;
  recovery_stale_ = true;
  if (settings_.reject_moving && pending_scan_ != nullptr) free_space_.add(*pending_scan_, laser);
  last_key_ = base_pose;
}

IcpResult LidarOdometry::match(const LidarScan& scan, const Pose2& predicted_base,
                               const Pose2& laser_in_base,
                               const std::optional<Twist2>& base_velocity, double reference) {
  pending_points_ = scanPoints(scan, base_velocity, laser_in_base, reference);
  const IcpResult result = matchFrom(predicted_base, laser_in_base);
  if (initialised_ && !result.ok) ++failed_;
  return result;
}

IcpPrior LidarOdometry::odometryPrior(const Pose2& predicted_base,
                                      const Pose2& laser_in_base) const {
  const Pose2 step = pose_.between(predicted_base);
  const double translation = settings_.prior_sigma_translation +
                             settings_.prior_sigma_translation_per_m * std::hypot(step.x, step.y);
  const double rotation =
      settings_.prior_sigma_rotation + settings_.prior_sigma_rotation_per_rad * std::abs(step.yaw);
  // In the units of the point residuals: the points' variance (the Huber scale squared) over
  // the prior's.
  const double points = settings_.icp.huber * settings_.icp.huber;
  IcpPrior prior;
  prior.pose = predicted_base.compose(laser_in_base);
  prior.information.diagonal() << points / (translation * translation),
      points / (translation * translation), points / (rotation * rotation);
  return prior;
}

IcpResult LidarOdometry::matchFrom(const Pose2& predicted_base, const Pose2& laser_in_base,
                                   const IcpPrior* prior) {
  IcpResult result;
  result.pose = predicted_base;
  if (!initialised_) return result;
  Pose2 guess = predicted_base.compose(laser_in_base);
  if (settings_.matcher == LidarOdometrySettings::Matcher::kCorrelativeIcp) {
    if (correlative_stale_) {
      correlative_.setMap(map_);
      correlative_stale_ = false;
    }
    guess = correlative_.match(pending_points_, guess);
  }
  result = matchPointToLine(pending_points_, map_, guess, settings_.icp, prior);
  const Pose2 laser = result.pose;
  result.pose = laser.compose(laser_in_base.inverse());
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

namespace {

// More of the scan's points found the map; equal counts go to the tighter fit.
bool fitsBetter(const IcpResult& a, const IcpResult& b) {
  return a.matches != b.matches ? a.matches > b.matches : a.rms < b.rms;
}

}  // namespace

bool LidarOdometry::rejectMoving(const LidarScan& scan, const Pose2& laser_pose) {
  if (!settings_.reject_moving || free_space_.empty()) return false;
  const double c = std::cos(laser_pose.yaw), s = std::sin(laser_pose.yaw);
  const size_t before = pending_points_.size();
  pending_points_.erase(std::remove_if(pending_points_.begin(), pending_points_.end(),
                                       [&](const Eigen::Vector2d& p) {
                                         const Eigen::Vector2d world(
                                             c * p.x() - s * p.y() + laser_pose.x,
                                             s * p.x() + c * p.y() + laser_pose.y);
                                         return free_space_.seenThrough(world);
                                       }),
                        pending_points_.end());
  moving_scan_points_ += before - pending_points_.size();
  const size_t removed = map_.removeIf([&](const Eigen::Vector2d& p) {
    return SeenFreeSpace::seenThrough(scan, laser_pose, p, settings_.free_space_margin,
                                      settings_.free_space_margin_per_m);
  });
  if (removed > 0) {
    removed_map_points_ += removed;
    correlative_stale_ = true;
    recovery_stale_ = true;
  }
  return removed > 0 || pending_points_.size() != before;
}

bool LidarOdometry::acceptable(const IcpResult& result, const Pose2& prior, double linear_bound,
                               double angular_bound) const {
  if (!result.ok) return false;
  const double points = static_cast<double>(pending_points_.size());
  if (result.matches < settings_.min_matched_fraction * points) return false;
  const Pose2 correction = prior.between(result.pose);
  return std::hypot(correction.x, correction.y) <= linear_bound &&
         std::abs(normalizeAngle(correction.yaw)) <= angular_bound;
}

std::optional<IcpResult> LidarOdometry::recover(const Pose2& prior, const Pose2& laser_in_base) {
  const double window = settings_.recovery_window;
  const double angular_window = settings_.recovery_angular_window;
  if (window <= 0.0 && angular_window <= 0.0) return std::nullopt;
  if (recovery_stale_) {
    std::vector<Eigen::Vector2d> points;
    points.reserve(map_.size());
    for (size_t i = 0; i < map_.size(); ++i) points.push_back(map_.point(i));
    BranchAndBoundSettings grid;
    grid.resolution = settings_.correlative.resolution;
    grid.sigma = settings_.correlative.sigma;
    recovery_ = std::make_unique<BranchAndBoundMatcher>(points, grid);
    recovery_stale_ = false;
  }
  Pose2 found;
  if (!recovery_->match(pending_points_, prior.compose(laser_in_base), window, angular_window,
                        settings_.recovery_min_score, &found)) {
    return std::nullopt;
  }
  IcpResult refined = matchPointToLine(pending_points_, map_, found, settings_.icp);
  refined.pose = refined.pose.compose(laser_in_base.inverse());
  // The window's corner, and a cell of refinement beyond it.
  const double reach = std::hypot(window, window) + settings_.correlative.resolution;
  if (!acceptable(refined, prior, reach, angular_window + settings_.correlative.angular_step)) {
    return std::nullopt;
  }
  return refined;
}

Pose2 LidarOdometry::matchPending(const PriorPose& prior, const Pose2& laser_in_base,
                                  const IcpPrior* wheels) {
  const IcpResult result = matchFrom(prior.pose, laser_in_base, wheels);
  if (initialised_ && !result.ok) ++failed_;
  std::optional<IcpResult> best;
  if (acceptable(result, prior.pose, settings_.max_correction, settings_.max_correction_angle)) {
    best = result;
  }
  // A rejected odometry step is a second hypothesis: the constant-velocity prediction it was
  // judged by is only as good as the stamps, and real logs' stamps jitter.
  if (prior.rejected_odometry) {
    const IcpResult other = matchFrom(*prior.rejected_odometry, laser_in_base);
    if (acceptable(other, *prior.rejected_odometry, settings_.max_correction,
                   settings_.max_correction_angle) &&
        (!best || fitsBetter(other, *best))) {
      best = other;
    }
  }
  if (best) return best->pose;
  if (!initialised_) return prior.pose;
  if (result.ok) ++refused_;
  if (const std::optional<IcpResult> recovered = recover(prior.pose, laser_in_base)) {
    ++recovered_;
    return recovered->pose;
  }
  return prior.pose;
}

Pose2 LidarOdometry::process(const LidarScan& scan, const std::optional<Pose2>& odometry,
                             const Pose2& laser_in_base,
                             const std::optional<Twist2>& base_velocity) {
  const PriorPose prior = prior_.predict(scan.time, odometry);
  pending_points_ = scanPoints(scan, base_velocity, laser_in_base);
  IcpPrior wheels;
  const bool weighted = settings_.odometry_prior && prior.source == PriorSource::kOdometry;
  if (weighted) wheels = odometryPrior(prior.pose, laser_in_base);
  // What moved is told from the prior, before it can pull the match along.
  if (initialised_) rejectMoving(scan, prior.pose.compose(laser_in_base));
  const Pose2 pose = matchPending(prior, laser_in_base, weighted ? &wheels : nullptr);
  pending_scan_ = &scan;
  commit(pose, laser_in_base);
  pending_scan_ = nullptr;
  prior_.commit(scan.time, pose_);
  return pose_;
}

}  // namespace slamsim::core
