#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamsim::core {

// A 2D grid of cell states on a metric frame. Cell (col, row) covers
// [origin_x + col*res, origin_x + (col+1)*res) x [origin_y + row*res, ...): row 0 is the
// lowest y, as in ROS's nav_msgs/OccupancyGrid (the PGM image stores it flipped).
class OccupancyRaster {
 public:
  enum class Cell : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

  OccupancyRaster() = default;
  OccupancyRaster(int width, int height, double resolution, double origin_x, double origin_y,
                  Cell fill = Cell::kUnknown);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }

  bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width_ && row < height_;
  }
  Cell at(int col, int row) const { return cells_[index(col, row)]; }
  void set(int col, int row, Cell value) { cells_[index(col, row)] = value; }

  // Cell holding a world point; may lie outside the raster (check with contains()).
  int colOf(double x) const;
  int rowOf(double y) const;
  double cellCenterX(int col) const { return origin_x_ + (col + 0.5) * resolution_; }
  double cellCenterY(int row) const { return origin_y_ + (row + 0.5) * resolution_; }
  // State at a world point; points outside the raster are unknown.
  Cell atPoint(double x, double y) const;

  // Distance along a ray from (x, y) to the first occupied cell, marching in steps of a tenth
  // of a cell; returns a negative value when the ray leaves the raster first.
  double castRay(double x, double y, double angle, double max_range) const;

  bool operator==(const OccupancyRaster& other) const;

 private:
  size_t index(int col, int row) const { return static_cast<size_t>(row) * width_ + col; }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.05;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<Cell> cells_;
};

}  // namespace slamsim::core
