#pragma once

#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// Every scan of a run, kept compactly (ranges as float, no beam times) so that a pipeline that
// revises its past can render its map again from the poses it believes now.
class ScanArchive {
 public:
  void add(const LidarScan& scan, const Pose2& laser_in_base);
  size_t size() const { return scans_.size(); }

  // The occupancy grid of every scan seen from base_poses[i] (one pose per archived scan).
  OccupancyRaster render(const std::vector<Pose2>& base_poses,
                         const OccupancyGrid::Settings& settings = {}) const;

 private:
  struct Entry {
    double angle_min = 0.0;
    double angle_increment = 0.0;
    Pose2 laser_in_base;
    std::vector<float> ranges;
  };
  std::vector<Entry> scans_;
};

}  // namespace slamsim::core
