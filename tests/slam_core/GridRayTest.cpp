#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include "slam_core/mapping/GridRay.h"

namespace slamsim::core {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells cellsOf(int col0, int row0, int col1, int row1) {
  Cells cells;
  for (GridRay ray(col0, row0, col1, row1); !ray.done(); ray.next()) {
    cells.emplace_back(ray.col(), ray.row());
  }
  return cells;
}

TEST(GridRayTest, StartsAtTheStartCellAndStopsBeforeTheEnd) {
  EXPECT_EQ(cellsOf(0, 0, 3, 0), (Cells{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(cellsOf(2, 5, 2, 2), (Cells{{2, 5}, {2, 4}, {2, 3}}));
  EXPECT_EQ(cellsOf(-1, -1, 2, 2), (Cells{{-1, -1}, {0, 0}, {1, 1}}));
}

TEST(GridRayTest, ARayWithinOneCellCrossesNothing) { EXPECT_TRUE(cellsOf(4, -7, 4, -7).empty()); }

// A shallow line: the row changes where the true line crosses the half-cell.
TEST(GridRayTest, ShallowLineStepsLikeBresenham) {
  EXPECT_EQ(cellsOf(0, 0, 5, 2), (Cells{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
  EXPECT_EQ(cellsOf(0, 0, -5, -2), (Cells{{0, 0}, {-1, 0}, {-2, -1}, {-3, -1}, {-4, -2}}));
}

// In every octant: one cell per step along the major axis, each a neighbour of the one before,
// never farther than half a cell from the true line, and the end cell next after the last.
TEST(GridRayTest, EveryOctantGivesAConnectedThinLine) {
  for (int c1 = -6; c1 <= 6; ++c1) {
    for (int r1 = -6; r1 <= 6; ++r1) {
      const Cells cells = cellsOf(0, 0, c1, r1);
      ASSERT_EQ(cells.size(), static_cast<size_t>(std::max(std::abs(c1), std::abs(r1))));
      if (cells.empty()) continue;
      Cells path = cells;
      path.emplace_back(c1, r1);
      for (size_t i = 0; i < path.size(); ++i) {
        const auto [c, r] = path[i];
        // Distance from the line through (0, 0) and (c1, r1), in cells along the minor axis.
        const double off =
            std::abs(static_cast<double>(c * r1 - r * c1)) / std::max(std::abs(c1), std::abs(r1));
        EXPECT_LE(off, 0.5 + 1e-12) << c1 << ", " << r1 << " at " << i;
        if (i == 0) continue;
        EXPECT_LE(std::abs(c - path[i - 1].first), 1);
        EXPECT_LE(std::abs(r - path[i - 1].second), 1);
      }
    }
  }
}

}  // namespace
}  // namespace slamsim::core
