#include "slam_core/mapping/OccupancyRaster.h"

#include <cmath>
#include <stdexcept>

namespace slamsim::core {

OccupancyRaster::OccupancyRaster(int width, int height, double resolution, double origin_x,
                                 double origin_y, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_x_(origin_x),
      origin_y_(origin_y),
      cells_(static_cast<size_t>(width) * height, fill) {
  if (width <= 0 || height <= 0 || !(resolution > 0.0)) {
    throw std::invalid_argument("OccupancyRaster: size and resolution must be positive");
  }
}

int OccupancyRaster::colOf(double x) const {
  return static_cast<int>(std::floor((x - origin_x_) / resolution_));
}

int OccupancyRaster::rowOf(double y) const {
  return static_cast<int>(std::floor((y - origin_y_) / resolution_));
}

OccupancyRaster::Cell OccupancyRaster::atPoint(double x, double y) const {
  const int col = colOf(x);
  const int row = rowOf(y);
  return contains(col, row) ? at(col, row) : Cell::kUnknown;
}

double OccupancyRaster::castRay(double x, double y, double angle, double max_range) const {
  const double step = resolution_ * 0.1;
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  for (double r = 0.0; r <= max_range; r += step) {
    const int col = colOf(x + r * dx);
    const int row = rowOf(y + r * dy);
    if (!contains(col, row)) return -1.0;
    if (at(col, row) == Cell::kOccupied) return r;
  }
  return -1.0;
}

bool OccupancyRaster::operator==(const OccupancyRaster& other) const {
  return width_ == other.width_ && height_ == other.height_ && resolution_ == other.resolution_ &&
         origin_x_ == other.origin_x_ && origin_y_ == other.origin_y_ && cells_ == other.cells_;
}

}  // namespace slamsim::core
