#pragma once

#include <cstdlib>

namespace slamsim::core {

// The cells of a grid that the straight line from cell (col0, row0) to cell (col1, row1)
// crosses, by Bresenham's algorithm with the error term of both axes (Bresenham 1965; the
// all-octant form): every step moves to one of the 8 neighbours, so no cell is skipped. Visits
// the start cell first and stops before the end cell, which a map updates its own way (a hit):
//   for (GridRay ray(c0, r0, c1, r1); !ray.done(); ray.next()) visit(ray.col(), ray.row());
class GridRay {
 public:
  GridRay(int col0, int row0, int col1, int row1)
      : col_(col0),
        row_(row0),
        col1_(col1),
        row1_(row1),
        dc_(std::abs(col1 - col0)),
        dr_(-std::abs(row1 - row0)),
        sc_(col0 < col1 ? 1 : -1),
        sr_(row0 < row1 ? 1 : -1),
        err_(dc_ + dr_) {}

  bool done() const { return col_ == col1_ && row_ == row1_; }
  int col() const { return col_; }
  int row() const { return row_; }
  void next() {
    const int e2 = 2 * err_;
    if (e2 >= dr_) {
      err_ += dr_;
      col_ += sc_;
    }
    if (e2 <= dc_) {
      err_ += dc_;
      row_ += sr_;
    }
  }

 private:
  int col_, row_;
  int col1_, row1_;
  int dc_, dr_;  // |d col|, -|d row|
  int sc_, sr_;  // step directions
  int err_;
};

}  // namespace slamsim::core
