#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/scan_matching/CorrelativeScanMatcher.h"
#include "slam_core/scan_matching/LocalMap2d.h"
#include "slam_core/scan_matching/PointToLineIcp.h"

namespace slamsim::core {

struct LidarOdometrySettings {
  enum class Matcher {
    kIcp,             // point-to-line ICP from the predicted pose
    kCorrelativeIcp,  // exhaustive correlative search in a window, then ICP refinement
  };
  Matcher matcher = Matcher::kIcp;
  CorrelativeSettings correlative;
  double key_distance = 0.5;  // m travelled before a scan becomes a key scan of the local map
  double key_angle = 0.2;     // rad turned, likewise (fewer key scans: less drift per metre)
  size_t key_scans = 25;      // key scans in the local map
  double voxel = 0.04;        // m, map and scan down-sampling
  double range_min = 0.05;    // m; nearer readings are dropped
  double range_max = 40.0;    // m; farther readings are dropped (sparse and noisy)
  IcpSettings icp;

  // The scenario keys of lidar_odom's slam: section (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.choice("matcher", matcher,
             {{"icp", Matcher::kIcp}, {"correlative", Matcher::kCorrelativeIcp}});
    f("key_distance", key_distance, Range::positive());
    f("key_angle", key_angle, Range::positive());
    f("key_scans", key_scans, Range::closed(1, 1000));
    f("voxel", voxel, Range::closed(0.001, 1.0));
    f("range_min", range_min, Range::nonNegative());
    f("range_max", range_max, Range::positive());
  }
};

// `lidar_odom`: scan-to-local-map matching. Each scan's pose is predicted from the previous
// estimate and the odometry increment since then (when odometry is given), then refined by
// point-to-line ICP against the points of the last key scans; the scan joins the local map
// when the robot has moved enough since the last key scan. No loop closure: drift is kept
// small, not removed.
class LidarOdometry {
 public:
  explicit LidarOdometry(const LidarOdometrySettings& settings = {});

  // Processes one scan. `odometry` is the robot's odometry pose at the scan (any frame; only
  // increments are used); `laser_in_base` the laser mount. Returns the base pose in the map
  // frame, whose origin is the first scan's base pose.
  Pose2 process(const LidarScan& scan, const std::optional<Pose2>& odometry,
                const Pose2& laser_in_base, const std::optional<Twist2>& base_velocity = {});
  // The map frame's origin: the base pose given to the first scan (identity by default).
  void setInitialPose(const Pose2& pose) { pose_ = pose; }

  // The two halves of process(), for filters that predict the pose themselves: match a scan
  // from a predicted base pose (the result is the matched base pose and its covariance), then
  // commit the pose the filter settled on, which updates the local map.
  IcpResult match(const LidarScan& scan, const Pose2& predicted_base, const Pose2& laser_in_base,
                  const std::optional<Twist2>& base_velocity = {}, double reference = 0.0);
  void commit(const Pose2& base_pose, const Pose2& laser_in_base);

  const Pose2& pose() const { return pose_; }
  int failedMatches() const { return failed_; }
  // Scan points in the sensor frame after range filtering and down-sampling. With a base
  // velocity and per-beam times, each point is first moved to where the sensor was at beam 0
  // (constant-velocity de-skew of a rotating scanner's motion distortion).
  // `reference` is the time (after beam 0) the points are de-skewed to.
  std::vector<Eigen::Vector2d> scanPoints(const LidarScan& scan,
                                          const std::optional<Twist2>& base_velocity = {},
                                          const Pose2& laser_in_base = {},
                                          double reference = 0.0) const;

 private:
  LidarOdometrySettings settings_;
  LocalMap2d map_;
  CorrelativeScanMatcher correlative_;
  bool correlative_stale_ = true;  // the map changed since the likelihood grid was built
  bool initialised_ = false;
  Pose2 pose_;
  std::optional<Pose2> last_odometry_;
  Pose2 last_key_;
  int failed_ = 0;
  std::vector<Eigen::Vector2d> pending_points_;  // the scan of the last match(), for commit()
  void addKey(const std::vector<Eigen::Vector2d>& points, const Pose2& base_pose,
              const Pose2& laser_in_base);
};

}  // namespace slamsim::core
