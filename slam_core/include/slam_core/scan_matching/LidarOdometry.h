#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/scan_matching/BranchAndBoundMatcher.h"
#include "slam_core/scan_matching/CorrelativeScanMatcher.h"
#include "slam_core/scan_matching/LocalMap2d.h"
#include "slam_core/scan_matching/MotionPrior.h"
#include "slam_core/scan_matching/PointToLineIcp.h"
#include "slam_core/scan_matching/SeenFreeSpace.h"
#include "slam_core/scan_matching/SparseSurfaceSamples.h"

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
  MotionPriorSettings motion_prior;
  // A match is refused when it moved further from its prior than a checked prior can be wrong
  // (a scan slid along a corridor, or locked onto a look-alike wall), or when too few of the
  // scan's points found the map at the end.
  double max_correction = 0.5;        // m
  double max_correction_angle = 0.5;  // rad
  double min_matched_fraction = 0.2;
  // A refused match is searched again over a wide window around the prior (branch and bound
  // over the local map's likelihood grid: every pose of the window is a hypothesis), refined by
  // ICP and checked against the window; failing that too, the prior stands for the scan.
  double recovery_window = 1.0;          // m, half-width in x and y
  double recovery_angular_window = 0.6;  // rad
  double recovery_min_score = 0.4;       // mean point likelihood of the best pose
  // A checked odometry step is also a prior in the match, with sigma = base + per_m * step
  // length (translation, both axes) and base + per_rad * |turn| (rotation): where the scene
  // leaves the pose free (a corridor's axis) the wheels decide; elsewhere the scan's hundreds
  // of points outweigh it. Off by default: on the Freiburg Intel log, whose wheels are poor, it
  // costs lidar_odom (0.18 -> 0.26 m), and sigmas loose enough to spare Intel cost ACES.
  bool odometry_prior = false;
  // Points on what moves: a scan point in space one of the last free_space_scans key scans saw
  // through is left out of the match and the map, and map points the scan sees through leave
  // the map (SeenFreeSpace); the margin grows by margin_per_m of the range.
  // Off by default: on the Freiburg ACES log it removes enough static structure (glass, door
  // edges, 1-degree beams at grazing angles) to cost graph 4 mm of relations error.
  bool reject_moving = false;
  size_t free_space_scans = 5;
  double free_space_margin = 0.3;  // m
  double free_space_margin_per_m = 0.03;
  // Map points that sample a wall more sparsely than a normal needs (SparseSurfaceSamples: a far
  // or grazing wall's beams land metres apart) pair with nothing in the ICP: paired point to
  // point, each follows the beam that landed there, which moves with the sensor, and holds the
  // scan where the map's scan was taken — a robot driving off along a corridor from a map of
  // one scan held still for 1.2 m (large_loop), and along featureless stretches the pull holds
  // back every step (lidar_odom on Intel: 0.177 -> 0.124 m with them left out).
  bool skip_sparse_surface_samples = true;
  double prior_sigma_translation = 0.02;  // m
  double prior_sigma_translation_per_m = 0.05;
  double prior_sigma_rotation = 0.01;  // rad
  double prior_sigma_rotation_per_rad = 0.05;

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
    f.section("motion_prior", motion_prior);
    f("max_correction", max_correction, Range::positive());
    f("max_correction_angle", max_correction_angle, Range::closed(0.0, M_PI));
    f("min_matched_fraction", min_matched_fraction, Range::closed(0.0, 1.0));
    f("recovery_window", recovery_window, Range::nonNegative());
    f("recovery_angular_window", recovery_angular_window, Range::closed(0.0, M_PI));
    f("recovery_min_score", recovery_min_score, Range::closed(0.0, 1.0));
    f("odometry_prior", odometry_prior);
    f("reject_moving", reject_moving);
    f("free_space_scans", free_space_scans, Range::closed(0, 100));
    f("free_space_margin", free_space_margin, Range::nonNegative());
    f("free_space_margin_per_m", free_space_margin_per_m, Range::nonNegative());
    f("prior_sigma_translation", prior_sigma_translation, Range::positive());
    f("prior_sigma_translation_per_m", prior_sigma_translation_per_m, Range::nonNegative());
    f("prior_sigma_rotation", prior_sigma_rotation, Range::positive());
    f("prior_sigma_rotation_per_rad", prior_sigma_rotation_per_rad, Range::nonNegative());
  }
};

// `lidar_odom`: scan-to-local-map matching. Each scan's pose is predicted by MotionPrior (the
// odometry step when it passes its checks, else constant velocity), then refined by
// point-to-line ICP against the points of the last key scans; a match that strays too far
// from the prior or fits too few points is searched again over a wide window, and refused if
// that fails too. The scan joins the local map when the robot has moved enough since the last
// key scan. No loop closure: drift is kept small, not removed.
class LidarOdometry {
 public:
  explicit LidarOdometry(const LidarOdometrySettings& settings = {});

  // Processes one scan. `odometry` is the robot's odometry pose at the scan (any frame; only
  // increments are used); `laser_in_base` the laser mount. Returns the base pose in the map
  // frame, whose origin is the first scan's base pose.
  Pose2 process(const LidarScan& scan, const std::optional<Pose2>& odometry,
                const Pose2& laser_in_base, const std::optional<Twist2>& base_velocity = {});
  // The map frame's origin: the base pose given to the first scan (identity by default).
  void setInitialPose(const Pose2& pose) {
    pose_ = pose;
    prior_.reset(pose);
  }

  // The two halves of process(), for filters that predict the pose themselves: match a scan
  // from a predicted base pose (the result is the matched base pose and its covariance), then
  // commit the pose the filter settled on, which updates the local map.
  IcpResult match(const LidarScan& scan, const Pose2& predicted_base, const Pose2& laser_in_base,
                  const std::optional<Twist2>& base_velocity = {}, double reference = 0.0);
  void commit(const Pose2& base_pose, const Pose2& laser_in_base);

  const Pose2& pose() const { return pose_; }
  int failedMatches() const { return failed_; }
  // Matches refused by the checks, and how many of them the wide search recovered.
  int refusedMatches() const { return refused_; }
  int recoveredMatches() const { return recovered_; }
  const MotionPrior& motionPrior() const { return prior_; }
  // Scan points left out as on something that moved, and map points removed as gone.
  size_t movingScanPoints() const { return moving_scan_points_; }
  size_t removedMapPoints() const { return removed_map_points_; }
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
  Pose2 last_key_;
  MotionPrior prior_;
  SeenFreeSpace free_space_;
  const LidarScan* pending_scan_ = nullptr;  // the scan being processed, for its key scan
  size_t moving_scan_points_ = 0;
  size_t removed_map_points_ = 0;
  std::unique_ptr<BranchAndBoundMatcher> recovery_;  // over the local map; rebuilt when stale
  bool recovery_stale_ = true;
  int failed_ = 0;
  int refused_ = 0;
  int recovered_ = 0;
  std::vector<Eigen::Vector2d> pending_points_;  // the scan of the last match(), for commit()
  void addKey(const std::vector<Eigen::Vector2d>& points, const Pose2& base_pose,
              const Pose2& laser_in_base);
  // ICP of the pending scan points from a predicted base pose (after the correlative search,
  // with that matcher).
  IcpResult matchFrom(const Pose2& predicted_base, const Pose2& laser_in_base,
                      const IcpPrior* prior = nullptr);
  // The odometry step from the last pose to `predicted_base` as a prior on the sensor pose.
  IcpPrior odometryPrior(const Pose2& predicted_base, const Pose2& laser_in_base) const;
  // The match passed its checks against the prior (both base poses).
  bool acceptable(const IcpResult& result, const Pose2& prior, double linear_bound,
                  double angular_bound) const;
  // Leaves out of the pending points those on something that moved, and out of the map what
  // the scan at `laser_pose` sees through; true when anything went.
  bool rejectMoving(const LidarScan& scan, const Pose2& laser_pose);
  // The pending points matched from the prior: its pose, the rejected odometry step's, or the
  // wide search's, whichever passes the checks and fits best; failing all, the prior.
  Pose2 matchPending(const PriorPose& prior, const Pose2& laser_in_base, const IcpPrior* wheels);
  // The wide search around the prior after a refused match; nullopt when it fails too.
  std::optional<IcpResult> recover(const Pose2& prior, const Pose2& laser_in_base);
};

}  // namespace slamsim::core
