#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/rbpf/SharedTileMap.h"

namespace slamsim::core {

// A scan as the particle filter uses it: beam end points in the laser frame at beam 0
// (de-skewed with the base's velocity when known), split into returns within the usable
// range and beams cut at that range (free space only).
struct RbpfScan {
  Pose2 laser_in_base;
  std::vector<Eigen::Vector2d> hits;
  // Each hit moved one map cell back towards the laser: where a real surface has free space.
  std::vector<Eigen::Vector2d> in_front;
  std::vector<Eigen::Vector2d> cut;  // no return before max_usable_range: free space only

  static RbpfScan prepare(const LidarScan& scan, const Pose2& laser_in_base,
                          double max_usable_range, double max_range, double resolution,
                          const std::optional<Twist2>& base_velocity);
};

// GMapping's scan matcher settings, with the ROS gmapping node's parameter names.
struct RbpfMatcherSettings {
  double sigma = 0.05;         // m^2 scale of the matching score exp(-d^2 / sigma)
  int kernel_size = 1;         // cells searched around each end point for the nearest surface
  double lstep = 0.05;         // m, first translation step of the hill climbing
  double astep = 0.05;         // rad, first rotation step
  int iterations = 5;          // step halvings before the climb stops
  double lsigma = 0.075;       // m^2 scale of the beam likelihood -d^2 / lsigma
  int lskip = 0;               // beams skipped between two used ones
  double minimum_score = 0.0;  // a match scoring less is not trusted (motion model kept)
  double occ_thresh = 0.25;    // hits / visits above which a cell is a surface
};

// Scores and likelihoods of a scan against a particle's map, and the hill climbing that finds
// the best pose (Grisetti et al.; GMapping's ScanMatcher). For each used beam the surface
// nearest to the end point is looked for in the kernel around it, among cells that are
// occupied while the cell one step back along the beam is not.
class RbpfScanMatcher {
 public:
  explicit RbpfScanMatcher(const RbpfMatcherSettings& settings) : settings_(settings) {}

  // sum over beams of exp(-d^2 / sigma), d the distance to the nearest surface point.
  double score(const SharedTileMap& map, const Pose2& base_pose, const RbpfScan& scan) const;
  // sum over beams of -d^2 / lsigma, or -0.5 / lsigma for a beam that meets no surface.
  double logLikelihood(const SharedTileMap& map, const Pose2& base_pose,
                       const RbpfScan& scan) const;
  // Hill climbing from `initial` in x, y and heading with steps halved `iterations` times.
  Pose2 optimize(const SharedTileMap& map, const Pose2& initial, const RbpfScan& scan,
                 double* best_score) const;
  const RbpfMatcherSettings& settings() const { return settings_; }

  // Inserts the scan seen from `base_pose` into the map.
  static void insert(SharedTileMap& map, const Pose2& base_pose, const RbpfScan& scan);

 private:
  // Calls visit(found, squared distance) for each used beam.
  template <class Visit>
  void matchBeams(const SharedTileMap& map, const Pose2& base_pose, const RbpfScan& scan,
                  Visit&& visit) const;

  RbpfMatcherSettings settings_;
};

}  // namespace slamsim::core
