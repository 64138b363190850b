// Which scan points sample a surface more sparsely than the beams resolve it (a far or grazing
// wall), told from the features that stand alone (a pole, a corner).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "slam_core/scan_matching/SparseSurfaceSamples.h"

namespace slamsim::core {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// Where one-degree beams from the origin, from `first_deg` on, hit the wall y = `wall`.
Points grazingWall(double wall, double first_deg, int count) {
  Points points;
  for (int k = 0; k < count; ++k) {
    const double a = (first_deg + k) * M_PI / 180.0;
    points.push_back({wall / std::tan(a), wall});
  }
  return points;
}

TEST(SparseSurfaceSamplesTest, AGrazingWallsInnerPointsAreSparseSamples) {
  // 7° to 14° on a wall 1.25 m to the side: 10.2 m down to 5.0 m, 0.4-1.4 m apart.
  const Points points = grazingWall(1.25, 7.0, 8);
  const std::vector<bool> sparse = sparseSurfaceSamples(points);
  ASSERT_EQ(sparse.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    // The ends have one neighbour only: nothing says they are on the line.
    EXPECT_EQ(sparse[i], i > 0 && i + 1 < points.size());
  }
}

TEST(SparseSurfaceSamplesTest, APoleBeforeAWallIsAFeature) {
  Points points = grazingWall(1.25, 7.0, 3);
  points.push_back({4.0, 0.8});  // a pole between the wall's beams
  const Points rest = grazingWall(1.25, 11.0, 3);
  points.insert(points.end(), rest.begin(), rest.end());
  const std::vector<bool> sparse = sparseSurfaceSamples(points);
  EXPECT_FALSE(sparse[3]);
  EXPECT_TRUE(sparse[1]);
  EXPECT_TRUE(sparse[5]);
}

TEST(SparseSurfaceSamplesTest, ACornerIsAFeature) {
  // Along y = 2 to the corner (3, 2), then down the wall x = 3.
  const Points points = {{1.0, 2.0}, {2.0, 2.0}, {3.0, 2.0}, {3.0, 1.0}, {3.0, 0.0}};
  const std::vector<bool> sparse = sparseSurfaceSamples(points);
  EXPECT_TRUE(sparse[1]);
  EXPECT_FALSE(sparse[2]);
  EXPECT_TRUE(sparse[3]);
}

TEST(SparseSurfaceSamplesTest, NeighboursBeyondTheGapMayBeOtherSurfaces) {
  const Points points = {{0.0, 3.0}, {2.5, 3.0}, {5.0, 3.0}};
  EXPECT_FALSE(sparseSurfaceSamples(points)[1]);
  SparseSurfaceSettings wide;
  wide.max_gap = 3.0;
  EXPECT_TRUE(sparseSurfaceSamples(points, wide)[1]);
}

TEST(SparseSurfaceSamplesTest, OffTheLineByMoreThanTheToleranceIsNot) {
  const Points points = {{0.0, 3.0}, {1.0, 3.06}, {2.0, 3.0}};
  EXPECT_FALSE(sparseSurfaceSamples(points)[1]);
  const Points noisy = {{0.0, 3.0}, {1.0, 3.04}, {2.0, 3.0}};
  EXPECT_TRUE(sparseSurfaceSamples(noisy)[1]);
}

}  // namespace
}  // namespace slamsim::core
