#include "slam_core/mapping/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "slam_core/mapping/GridRay.h"

namespace slamsim::core {

OccupancyGrid::OccupancyGrid() : OccupancyGrid(Settings{}) {}
OccupancyGrid::OccupancyGrid(const Settings& settings) : settings_(settings) {}

int OccupancyGrid::cellOf(double v) const {
  return static_cast<int>(std::floor(v / settings_.resolution));
}

void OccupancyGrid::ensure(int col, int row) {
  if (width_ > 0 && col >= col0_ && row >= row0_ && col < col0_ + width_ && row < row0_ + height_) {
    return;
  }
  // Grow with a margin so repeated growth stays rare.
  const int margin = 64;
  const int new_col0 = width_ == 0 ? col - margin : std::min(col0_, col - margin);
  const int new_row0 = width_ == 0 ? row - margin : std::min(row0_, row - margin);
  const int new_col1 = width_ == 0 ? col + margin : std::max(col0_ + width_, col + margin);
  const int new_row1 = width_ == 0 ? row + margin : std::max(row0_ + height_, row + margin);
  const int new_width = new_col1 - new_col0, new_height = new_row1 - new_row0;
  std::vector<float> grown(static_cast<size_t>(new_width) * new_height, 0.0f);
  for (int r = 0; r < height_; ++r) {
    std::copy_n(&log_odds_[static_cast<size_t>(r) * width_], width_,
                &grown[static_cast<size_t>(r + row0_ - new_row0) * new_width + (col0_ - new_col0)]);
  }
  log_odds_.swap(grown);
  col0_ = new_col0;
  row0_ = new_row0;
  width_ = new_width;
  height_ = new_height;
}

void OccupancyGrid::insert(const LidarScan& scan, const Pose2& sensor) {
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    insertRay(sensor, scan.angle_min + static_cast<double>(i) * scan.angle_increment,
              scan.ranges[i]);
  }
}

void OccupancyGrid::insertRay(const Pose2& sensor, double angle, double range) {
  const float clamp = static_cast<float>(settings_.clamp);
  const int c0 = cellOf(sensor.x), r0 = cellOf(sensor.y);
  ensure(c0, r0);
  const bool hit = std::isfinite(range);
  const double length = hit ? range : settings_.max_clear_range;
  if (length <= 0.0) return;
  const double a = sensor.yaw + angle;
  const int c1 = cellOf(sensor.x + length * std::cos(a)),
            r1 = cellOf(sensor.y + length * std::sin(a));
  ensure(c1, r1);
  for (GridRay ray(c0, r0, c1, r1); !ray.done(); ray.next()) {
    float& v = cell(ray.col(), ray.row());
    v = std::max(-clamp, v + static_cast<float>(settings_.log_odds_miss));
  }
  if (hit) {
    float& v = cell(c1, r1);
    v = std::min(clamp, v + static_cast<float>(settings_.log_odds_hit));
  }
}

OccupancyRaster OccupancyGrid::toRaster() const {
  if (width_ == 0) return OccupancyRaster(1, 1, settings_.resolution, 0.0, 0.0);
  OccupancyRaster raster(width_, height_, settings_.resolution, col0_ * settings_.resolution,
                         row0_ * settings_.resolution);
  const float occupied = std::log(0.65f / 0.35f), free = std::log(0.35f / 0.65f);
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      const float v = log_odds_[static_cast<size_t>(r) * width_ + c];
      raster.set(c, r,
                 v > occupied ? OccupancyRaster::Cell::kOccupied
                 : v < free   ? OccupancyRaster::Cell::kFree
                              : OccupancyRaster::Cell::kUnknown);
    }
  }
  return raster;
}

}  // namespace slamsim::core
