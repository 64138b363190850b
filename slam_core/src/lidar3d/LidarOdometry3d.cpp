#include "slam_core/lidar3d/LidarOdometry3d.h"

#include <algorithm>

#include "slam_core/geometry/Se3.h"
#include "slam_core/lidar3d/CloudFilters.h"

namespace slamsim::core {
namespace {

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points,
                                         const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back(pose * p);
  return out;
}

}  // namespace

void LidarOdometry3dSettings::validate(const config::ConfigNode& slam) const {
  if (range_max <= range_min) slam.fail("range_max", "must be greater than range_min");
  // PCL's voxel grid indexes its cells with 32-bit integers and leaves a scan unfiltered when
  // the cube around the sensor holds more: at half a voxel over 2 range_max per side, that is
  // a voxel finer than about range_max / 320.
  const double cells = 2.0 * range_max / (0.5 * voxel_size);
  if (cells * cells * cells >= 2147483647.0) {
    slam.fail("voxel_size", "must be at least range_max / 320 (" +
                                std::to_string(range_max / 320.0) +
                                " m here): PCL's voxel grid cannot index a finer one");
  }
}

LidarOdometry3d::LidarOdometry3d(const LidarOdometry3dSettings& settings,
                                 const Eigen::Isometry3d& initial)
    : settings_(settings),
      icp_(settings.icp),
      threshold_(settings.initial_threshold, settings.min_motion, settings.range_max),
      local_map_(settings.voxel_size, settings.max_points_per_voxel),
      map_(settings.map_resolution),
      pose_(initial) {}

std::vector<TimedPoint> LidarOdometry3d::deskewTimed(const PointCloud& cloud,
                                                     const Eigen::Isometry3d& sensor_in_base,
                                                     const Twist3& velocity) const {
  // Points are moved to the scan's end: its last firing, or its last point when the firing
  // times are not known.
  const float end = static_cast<float>(scanSpan(cloud));
  const bool moving = !velocity.isZero();
  const double r_min2 = settings_.range_min * settings_.range_min;
  const double r_max2 = settings_.range_max * settings_.range_max;
  std::vector<TimedPoint> out;
  out.reserve(cloud.points.size());
  // Points of one firing share a time: the motion is computed once per distinct time.
  float cached_time = -1.0f;
  Eigen::Isometry3d sensor_at_end = sensor_in_base;
  for (const PointCloud::Point& q : cloud.points) {
    const Eigen::Vector3d p(q.x, q.y, q.z);
    const double r2 = p.squaredNorm();
    if (r2 < r_min2 || r2 > r_max2) continue;
    const double before_end = static_cast<double>(q.time - end);  // <= 0
    if (moving && q.time != cached_time) {
      // The sensor at the point's instant, seen from the base at the scan's end.
      sensor_at_end = se3Exp(velocity * before_end) * sensor_in_base;
      cached_time = q.time;
    }
    out.push_back({sensor_at_end * p, before_end});
  }
  return out;
}

std::vector<Eigen::Vector3d> LidarOdometry3d::deskewedPoints(
    const PointCloud& cloud, const Eigen::Isometry3d& sensor_in_base,
    const Twist3& velocity) const {
  return positionsOf(deskewTimed(cloud, sensor_in_base, velocity));
}

LidarOdometry3d::Thinned LidarOdometry3d::thin(const std::vector<TimedPoint>& deskewed) const {
  Thinned t;
  t.frame = removeStatisticalOutliers(voxelDownsample(deskewed, 0.5 * settings_.voxel_size),
                                      settings_.outlier_neighbours, settings_.outlier_std_ratio);
  t.source = voxelDownsample(t.frame, 1.5 * settings_.voxel_size);
  return t;
}

// Moves thinned points de-skewed for the velocity `from` to where the velocity `to` puts them:
// back to the sensor's pose at each point's instant, then forward again.
void LidarOdometry3d::redeskew(std::vector<TimedPoint>& points, const Twist3& from,
                               const Twist3& to) {
  for (TimedPoint& p : points) {
    p.position = se3Exp(to * p.time) * (se3Exp(from * -p.time) * p.position);
  }
}

double LidarOdometry3d::scanSpan(const PointCloud& cloud) {
  if (cloud.duration > 0.0) return cloud.duration;
  float end = 0.0f;
  for (const PointCloud::Point& p : cloud.points) end = std::max(end, p.time);
  return end;
}

Twist3 LidarOdometry3d::velocityFor(const std::optional<WheelOdometry>& odometry) const {
  Twist3 velocity = Twist3::Zero();
  if (odometry && odometry->velocity) {
    velocity << odometry->velocity->vx, odometry->velocity->vy, 0.0, 0.0, 0.0,
        odometry->velocity->wz;
  } else if (last_interval_ > 0.0) {
    velocity = se3Log(last_motion_) / last_interval_;
  }
  return velocity;
}

Eigen::Isometry3d LidarOdometry3d::predictedMotion(const Twist3& velocity, double interval,
                                                   const std::optional<WheelOdometry>& odometry,
                                                   const std::optional<Pose2>& previous) const {
  if (!odometry || !previous) return se3Exp(velocity * interval);  // constant velocity
  // The wheels' planar increment, in the base frame of the last scan.
  const Pose2 step = previous->between(odometry->pose);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(step.x, step.y, 0.0);
  motion.linear() = Eigen::AngleAxisd(step.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return motion;
}

Eigen::Isometry3d LidarOdometry3d::registerScan(Thinned& thinned, const Eigen::Isometry3d& previous,
                                                const Eigen::Isometry3d& prediction,
                                                double interval, Twist3& deskew_velocity,
                                                bool& converged) {
  const double sigma = threshold_.sigma();
  Eigen::Isometry3d estimate = prediction;
  // Later passes need the scan's own motion, which needs a positive interval.
  const int passes = settings_.deskew && interval > 0.0 ? settings_.deskew_passes : 1;
  for (int pass = 0; pass < passes; ++pass) {
    if (pass > 0) {
      const Twist3 found = se3Log(previous.inverse() * estimate) / interval;
      redeskew(thinned.frame, deskew_velocity, found);
      redeskew(thinned.source, deskew_velocity, found);
      deskew_velocity = found;
    }
    const VoxelMapIcp3dResult icp =
        icp_.align(positionsOf(thinned.source), local_map_, estimate, 3.0 * sigma, sigma / 3.0);
    estimate = icp.pose;
    iterations_ += icp.iterations;
    converged = icp.converged;
  }
  return estimate;
}

LidarOdometry3d::Registration LidarOdometry3d::process(
    const PointCloud& cloud, const Eigen::Isometry3d& sensor_in_base,
    const std::optional<WheelOdometry>& odometry) {
  Registration result;
  result.time = scanEnd(cloud);
  const double interval = result.time - last_time_;
  const Twist3 velocity = velocityFor(odometry);
  Twist3 deskew_velocity = settings_.deskew ? velocity : Twist3::Zero();
  Thinned thinned = thin(deskewTimed(cloud, sensor_in_base, deskew_velocity));
  const std::optional<Pose2> previous_odometry = last_odometry_;
  last_odometry_ = odometry ? std::optional<Pose2>(odometry->pose) : std::nullopt;
  if (!first_) {
    const Eigen::Isometry3d previous = pose_;
    const Eigen::Isometry3d prediction =
        previous * predictedMotion(velocity, interval, odometry, previous_odometry);
    // With nothing to register against (the scans so far were empty) the prediction stands.
    pose_ = prediction;
    if (!local_map_.empty() && !thinned.source.empty()) {
      pose_ =
          registerScan(thinned, previous, prediction, interval, deskew_velocity, result.converged);
      if (!result.converged) ++unconverged_;
      ++registrations_;
      threshold_.addCorrection(prediction.inverse() * pose_);
    }
    if (interval > 0.0) {
      last_motion_ = previous.inverse() * pose_;
      last_interval_ = interval;
    }
  }
  first_ = false;
  last_time_ = result.time;
  result.pose = pose_;
  local_map_.add(transformed(positionsOf(thinned.frame), pose_));
  local_map_.removeFarFrom(pose_.translation(), settings_.range_max);
  // The whole scan, de-skewed with the motion it was registered with, for the map.
  map_.add(transformed(deskewedPoints(cloud, sensor_in_base, deskew_velocity), pose_));
  return result;
}

double LidarOdometry3d::meanIterations() const {
  return registrations_ == 0
             ? 0.0
             : static_cast<double>(iterations_) / static_cast<double>(registrations_);
}

}  // namespace slamsim::core
