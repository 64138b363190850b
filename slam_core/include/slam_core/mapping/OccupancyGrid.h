#pragma once

#include <cstdint>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// A log-odds occupancy grid that grows to fit the scans inserted into it. Each beam marks the
// cells it crosses as more likely free (Bresenham) and its end cell as more likely occupied;
// beams without a return clear up to `max_clear_range`. Log-odds are clamped so that the map
// can change its mind (Thrun et al., Probabilistic Robotics, ch. 9).
class OccupancyGrid {
 public:
  struct Settings {
    double resolution = 0.05;
    double log_odds_hit = 0.85;   // ln(0.7 / 0.3)
    double log_odds_miss = -0.2;  // ln(0.45 / 0.55): beams grazing a wall must not erase it
    double clamp = 3.5;
    // m cleared along beams without a return. None by default: a missing return is as often a
    // dropout, glass or a dark surface as open space, and clearing along dropouts erased
    // walls (living room map IoU 0.85 with 6 m, 0.98 without).
    double max_clear_range = 0.0;
  };
  OccupancyGrid();
  explicit OccupancyGrid(const Settings& settings);

  void insert(const LidarScan& scan, const Pose2& sensor_pose);
  // One ray from the sensor: its angle in the sensor frame and its range (+inf: no return).
  void insertRay(const Pose2& sensor_pose, double angle, double range);
  // Occupied above probability 0.65, free below 0.35, unknown otherwise (map_server's
  // thresholds); the raster covers every cell touched.
  OccupancyRaster toRaster() const;
  bool empty() const { return width_ == 0; }

 private:
  void ensure(int col, int row);
  float& cell(int col, int row) {
    return log_odds_[static_cast<size_t>(row - row0_) * width_ + (col - col0_)];
  }
  int cellOf(double v) const;

  Settings settings_;
  int col0_ = 0, row0_ = 0, width_ = 0, height_ = 0;
  std::vector<float> log_odds_;
};

}  // namespace slamsim::core
