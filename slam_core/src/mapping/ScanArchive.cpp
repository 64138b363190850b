#include "slam_core/mapping/ScanArchive.h"

#include <stdexcept>

namespace slamsim::core {

void ScanArchive::add(const LidarScan& scan, const Pose2& laser_in_base) {
  Entry entry;
  entry.angle_min = scan.angle_min;
  entry.angle_increment = scan.angle_increment;
  entry.laser_in_base = laser_in_base;
  entry.ranges.assign(scan.ranges.begin(), scan.ranges.end());
  scans_.push_back(std::move(entry));
}

OccupancyRaster ScanArchive::render(const std::vector<Pose2>& base_poses,
                                    const OccupancyGrid::Settings& settings) const {
  if (base_poses.size() != scans_.size()) {
    throw std::invalid_argument("ScanArchive::render: one pose per archived scan expected");
  }
  OccupancyGrid grid(settings);
  LidarScan scan;
  for (size_t i = 0; i < scans_.size(); ++i) {
    const Entry& e = scans_[i];
    scan.angle_min = e.angle_min;
    scan.angle_increment = e.angle_increment;
    scan.ranges.assign(e.ranges.begin(), e.ranges.end());
    grid.insert(scan, base_poses[i].compose(e.laser_in_base));
  }
  return grid.toRaster();
}

}  // namespace slamsim::core
