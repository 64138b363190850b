#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/Se3.h"
#include "slam_core/lidar3d/AdaptiveThreshold.h"
#include "slam_core/lidar3d/CloudFilters.h"
#include "slam_core/lidar3d/VoxelCentroidMap.h"
#include "slam_core/lidar3d/VoxelHashMap.h"
#include "slam_core/lidar3d/VoxelMapIcp3d.h"
#include "slam_core/messages/PointCloud.h"

namespace slamsim::core {

struct LidarOdometry3dSettings {
  double voxel_size = 0.5;        // m, the local map's voxel (KISS-ICP: about range_max / 100)
  int max_points_per_voxel = 20;  // local map density bound
  double range_min = 0.5;         // m; nearer returns (the robot, the mast) are dropped
  double range_max = 60.0;        // m; farther returns are dropped, and so is the map beyond
  // The correspondence sigma before any registration, and the smallest correction that
  // shapes it. KISS-ICP's 2 m and 0.1 m suit a car; a robot at walking pace, predicted by its
  // wheels, is off by centimetres, and a wide first kernel lets the rings of the first scans
  // pull the pose back towards where they fell.
  double initial_threshold = 0.5;  // m
  double min_motion = 0.02;        // m
  bool deskew = true;              // move each point to the scan's last instant
  // Registrations per scan: after the first, the scan is de-skewed again with the motion it
  // was just registered with, which follows an accelerating robot that the last scan's
  // velocity lags behind.
  int deskew_passes = 2;
  int outlier_neighbours = 8;      // statistical outlier removal's k; 0 switches it off
  double outlier_std_ratio = 2.0;  // its threshold in standard deviations
  double map_resolution = 0.1;     // m, map.pcd's voxel
  // Predict each scan's motion from the wheel odometry when there is any (a ground robot's
  // usual prior); off, the prediction is KISS-ICP's constant velocity alone.
  bool wheel_odometry = true;
  VoxelMapIcp3dSettings icp;

  // The scenario keys of lidar_odom_3d's slam: section (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("voxel_size", voxel_size, Range::closed(0.01, 10.0));
    f("max_points_per_voxel", max_points_per_voxel, Range::closed(1, 1000));
    f("range_min", range_min, Range::nonNegative());
    f("range_max", range_max, Range::positive());
    f("initial_threshold", initial_threshold, Range::positive());
    f("min_motion", min_motion, Range::positive());
    f("deskew", deskew);
    f("deskew_passes", deskew_passes, Range::closed(1, 10));
    f("outlier_neighbours", outlier_neighbours, Range::closed(0, 100));
    f("outlier_std_ratio", outlier_std_ratio, Range::positive());
    f("map_resolution", map_resolution, Range::closed(0.01, 10.0));
    f("wheel_odometry", wheel_odometry);
    f("point_to_plane", icp.point_to_plane);
    f("icp_iterations", icp.max_iterations, Range::closed(1, 1000));
  }
  // Checks across keys, after fields().
  void validate(const config::ConfigNode& slam) const;
};

// `lidar_odom_3d`'s odometry, after KISS-ICP (Vizzo et al. 2023): each scan is de-skewed with
// the motion predicted for it, thinned (voxel grid, statistical outlier removal), and
// registered to a voxel-hashed local map by robust ICP from the prediction, pairing points
// within three sigmas of how far past predictions were off; then de-skewed again with the
// motion just found and registered once more. The prediction is the wheel odometry's
// increment when the robot reports one, else KISS-ICP's constant velocity. No loop closure:
// drift is kept small, not removed.
class LidarOdometry3d {
 public:
  // `initial` is the base pose at the first scan, in the map frame.
  LidarOdometry3d(const LidarOdometry3dSettings& settings, const Eigen::Isometry3d& initial);

  // The wheel odometry at the scan's last instant, when the robot has any: its pose (any
  // frame; increments are used) predicts the motion since the last scan, its velocity
  // de-skews the scan's first registration.
  struct WheelOdometry {
    Pose2 pose;
    std::optional<Twist2> velocity;
  };

  struct Registration {
    double time = 0.0;  // the scan's end (its last firing), which its points are moved to
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // base pose in the map frame
    bool converged = true;
  };
  // The instant of the scan's last firing (or, not knowing it, of its last point).
  static double scanEnd(const PointCloud& cloud) { return cloud.time + scanSpan(cloud); }
  // The same, after the scan's start.
  static double scanSpan(const PointCloud& cloud);
  // Registers one scan from a sensor mounted at `sensor_in_base`.
  Registration process(const PointCloud& cloud, const Eigen::Isometry3d& sensor_in_base,
                       const std::optional<WheelOdometry>& odometry = std::nullopt);

  // The scan's returns within range, in the base frame at its last point's instant, for a base
  // moving at `velocity` (a twist per second in the base frame; zero: no de-skew).
  std::vector<Eigen::Vector3d> deskewedPoints(const PointCloud& cloud,
                                              const Eigen::Isometry3d& sensor_in_base,
                                              const Twist3& velocity) const;

  const VoxelCentroidMap& map() const { return map_; }
  const VoxelHashMap& localMap() const { return local_map_; }
  double sigma() const { return threshold_.sigma(); }
  int unconvergedRegistrations() const { return unconverged_; }
  double meanIterations() const;

 private:
  LidarOdometry3dSettings settings_;
  VoxelMapIcp3d icp_;
  AdaptiveThreshold threshold_;
  VoxelHashMap local_map_;
  VoxelCentroidMap map_;
  // The scan thinned for the map (voxel grid at half a voxel, outliers removed) and for ICP
  // (1.5 voxels), as in KISS-ICP.
  struct Thinned {
    std::vector<TimedPoint> frame;
    std::vector<TimedPoint> source;
  };
  Thinned thin(const std::vector<TimedPoint>& deskewed) const;
  // deskewedPoints() with each point's instant, in seconds before the scan's end (<= 0).
  std::vector<TimedPoint> deskewTimed(const PointCloud& cloud,
                                      const Eigen::Isometry3d& sensor_in_base,
                                      const Twist3& velocity) const;
  static void redeskew(std::vector<TimedPoint>& points, const Twist3& from, const Twist3& to);
  // The base's velocity over a scan: the wheels', or the last registration's motion.
  Twist3 velocityFor(const std::optional<WheelOdometry>& odometry) const;
  // The motion since the last scan: the wheels' increment, or constant velocity.
  Eigen::Isometry3d predictedMotion(const Twist3& velocity, double interval,
                                    const std::optional<WheelOdometry>& odometry,
                                    const std::optional<Pose2>& previous) const;
  // ICP from the prediction, then again after de-skewing with the motion found (the passes);
  // `deskew_velocity` ends as the velocity the scan's points were last de-skewed with.
  Eigen::Isometry3d registerScan(Thinned& thinned, const Eigen::Isometry3d& previous,
                                 const Eigen::Isometry3d& prediction, double interval,
                                 Twist3& deskew_velocity, bool& converged);
  Eigen::Isometry3d pose_;
  // The last registration's motion and the time it spanned: the constant-velocity model.
  Eigen::Isometry3d last_motion_ = Eigen::Isometry3d::Identity();
  double last_interval_ = 0.0;
  double last_time_ = 0.0;
  std::optional<Pose2> last_odometry_;
  bool first_ = true;
  int unconverged_ = 0;
  long iterations_ = 0;
  long registrations_ = 0;
};

}  // namespace slamsim::core
