#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// What the last few key scans saw to be empty: each scan's beams, from where it was taken.
// A point that lies short of where such a beam ended stands in space that scan saw through —
// something that has moved there since (a person walking, a cart pushed), or that stood there
// and has gone, when the test runs the other way. The scan matcher leaves such points out of
// its matches and out of its map, so the map keeps the static world only. Beams without a
// return say nothing (a dropout is no evidence of free space), and a margin that grows with
// range absorbs the noise and the pose error of a scan matched a moment ago.
class SeenFreeSpace {
 public:
  // `scans`: how many key scans to remember; `margin` (m) plus `margin_per_m` of the range.
  SeenFreeSpace(size_t scans, double margin, double margin_per_m);

  // Remembers `scan` as seen from `laser_pose` (map frame); the oldest beyond the limit goes.
  void add(const LidarScan& scan, const Pose2& laser_pose);
  // True when a remembered scan's beam towards `point` (map frame) ended beyond it by more
  // than the margin.
  bool seenThrough(const Eigen::Vector2d& point) const;
  // The same, against one scan only: `scan` from `laser_pose`, not remembered.
  static bool seenThrough(const LidarScan& scan, const Pose2& laser_pose,
                          const Eigen::Vector2d& point, double margin, double margin_per_m);
  bool empty() const { return scans_.empty(); }

 private:
  struct Remembered {
    Pose2 laser_pose;
    LidarScan scan;
  };
  size_t max_scans_;
  double margin_;
  double margin_per_m_;
  std::deque<Remembered> scans_;
};

}  // namespace slamsim::core
