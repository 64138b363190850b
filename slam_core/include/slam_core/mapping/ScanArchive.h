#pragma once

#include <optional>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// Every scan of a run, kept compactly (a float range per beam, and a float angle correction
// when de-skewed) so that a pipeline that revises its past can render its map again from the
// poses it believes now.
class ScanArchive {
 public:
  // With the base's velocity and the scan's beam times, each beam is moved to where the sensor
  // was at beam 0 (constant-velocity de-skew), the instant the scan's pose refers to.
  void add(const LidarScan& scan, const Pose2& laser_in_base,
           const std::optional<Twist2>& base_velocity = {});
  size_t size() const { return scans_.size(); }

  // The occupancy grid of every scan seen from base_poses[i] (one pose per archived scan).
  OccupancyRaster render(const std::vector<Pose2>& base_poses,
                         const OccupancyGrid::Settings& settings = {}) const;

 private:
  struct Entry {
    Pose2 laser_in_base;
    double angle_min = 0.0;
    double angle_increment = 0.0;
    std::vector<float> angle_offsets;  // de-skew correction per beam (empty: none)
    std::vector<float> ranges;         // +inf: no return
  };
  std::vector<Entry> scans_;
};

}  // namespace slamsim::core
