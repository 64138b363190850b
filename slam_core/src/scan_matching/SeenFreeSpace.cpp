#include "slam_core/scan_matching/SeenFreeSpace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamsim::core {

SeenFreeSpace::SeenFreeSpace(size_t scans, double margin, double margin_per_m)
    : max_scans_(scans), margin_(margin), margin_per_m_(margin_per_m) {}

void SeenFreeSpace::add(const LidarScan& scan, const Pose2& laser_pose) {
  if (max_scans_ == 0) return;
  Remembered r{laser_pose, scan};
  r.scan.beam_time.clear();  // not needed, and the largest part of a scan
  scans_.push_back(std::move(r));
  while (scans_.size() > max_scans_) scans_.pop_front();
}

bool SeenFreeSpace::seenThrough(const Eigen::Vector2d& point) const {
  for (const Remembered& r : scans_) {
    if (seenThrough(r.scan, r.laser_pose, point, margin_, margin_per_m_)) return true;
  }
  return false;
}

bool SeenFreeSpace::seenThrough(const LidarScan& scan, const Pose2& laser_pose,
                                const Eigen::Vector2d& point, double margin, double margin_per_m) {
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) return false;
  const Pose2 local = laser_pose.between({point.x(), point.y(), 0.0});
  const double range = std::hypot(local.x, local.y);
  const double bearing = std::atan2(local.y, local.x);
  // The beam nearest the bearing, in the scan's own angle convention (it may start anywhere).
  const double turns = (bearing - scan.angle_min) / (2.0 * M_PI);
  double offset = bearing - scan.angle_min - std::floor(turns) * 2.0 * M_PI;
  const long beams = static_cast<long>(scan.ranges.size());
  const bool full_circle = beams * scan.angle_increment >= 2.0 * M_PI - 1e-6;
  const long beam = std::lround(offset / scan.angle_increment);
  if (beam > beams || (!full_circle && beam == beams)) return false;  // outside the view
  // The point must be short of its beam and of both neighbours: the edge of an object, where
  // one beam passes it and the next hits it, stays.
  double ended = std::numeric_limits<double>::infinity();
  for (long b = beam - 1; b <= beam + 1; ++b) {
    if (!full_circle && (b < 0 || b >= beams)) continue;
    const double r = scan.ranges[static_cast<size_t>((b + beams) % beams)];
    // No return: no evidence of free space.
    if (!std::isfinite(r) || (scan.range_max > 0.0 && r >= scan.range_max)) return false;
    ended = std::min(ended, r);
  }
  return range + margin + margin_per_m * range < ended;
}

}  // namespace slamsim::core
