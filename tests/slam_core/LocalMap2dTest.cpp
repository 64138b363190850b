// The local map a scan is matched against: which points it keeps (voxel filter, key-scan
// window), which one a query finds, and which points get a normal.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// Points on the centres of 5 cm voxels, so no filter decision sits on a voxel boundary.
Eigen::Vector2d voxelCentre(int i, int j, double voxel = 0.05) {
  return {(i + 0.5) * voxel, (j + 0.5) * voxel};
}

// A straight wall from `from` along `direction` (unit), one point every 5 cm.
Points wall(const Eigen::Vector2d& from, const Eigen::Vector2d& direction, int count) {
  Points points;
  for (int k = 0; k < count; ++k) points.push_back(from + 0.05 * k * direction);
  return points;
}

TEST(LocalMap2dTest, EmptyMapFindsNothing) {
  LocalMap2d map;
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.size(), 0u);
  EXPECT_EQ(map.nearest({0.0, 0.0}, 100.0), -1);
}

TEST(LocalMap2dTest, NearestReturnsTheClosestPointWithinTheDistance) {
  LocalMap2d map(5, 0.05);
  map.addKeyScan({{0.0, 0.0}, {1.0, 0.0}, {0.0, 2.0}, {-3.0, -3.0}});
  ASSERT_EQ(map.size(), 4u);
  const long near_origin = map.nearest({0.1, 0.05}, 0.5);
  ASSERT_GE(near_origin, 0);
  EXPECT_EQ(map.point(near_origin), Eigen::Vector2d(0.0, 0.0));
  const long near_second = map.nearest({0.8, 0.1}, 0.5);
  ASSERT_GE(near_second, 0);
  EXPECT_EQ(map.point(near_second), Eigen::Vector2d(1.0, 0.0));
  const long near_far = map.nearest({-2.9, -3.1}, 0.5);
  ASSERT_GE(near_far, 0);
  EXPECT_EQ(map.point(near_far), Eigen::Vector2d(-3.0, -3.0));
}

TEST(LocalMap2dTest, NearestBeyondTheMaximumDistanceIsNone) {
  LocalMap2d map(5, 0.05);
  map.addKeyScan({{0.0, 0.0}, {1.0, 0.0}});
  // (0.5, 0.4) is 0.640 m from both points.
  EXPECT_EQ(map.nearest({0.5, 0.4}, 0.63), -1);
  EXPECT_GE(map.nearest({0.5, 0.4}, 0.65), 0);
  EXPECT_EQ(map.nearest({10.0, 10.0}, 1.0), -1);
}

TEST(LocalMap2dTest, VoxelFilterKeepsOnePointPerVoxel) {
  LocalMap2d map(5, 0.1);
  // Three points in voxel (0, 0), two in voxel (3, 0).
  map.addKeyScan({{0.01, 0.01}, {0.05, 0.05}, {0.09, 0.02}, {0.31, 0.0}, {0.39, 0.09}});
  EXPECT_EQ(map.size(), 2u);
}

TEST(LocalMap2dTest, NewestKeyScanWinsAVoxelSharedWithAnOlderOne) {
  LocalMap2d map(5, 0.1);
  map.addKeyScan({{0.02, 0.02}});
  map.addKeyScan({{0.08, 0.08}});
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map.point(0), Eigen::Vector2d(0.08, 0.08));
}

TEST(LocalMap2dTest, OldestKeyScanDropsOutBeyondTheWindow) {
  LocalMap2d map(2, 0.05);
  const Eigen::Vector2d first = voxelCentre(0, 0), second = voxelCentre(40, 0),
                        third = voxelCentre(0, 40);
  map.addKeyScan({first});
  map.addKeyScan({second});
  EXPECT_EQ(map.size(), 2u);
  EXPECT_GE(map.nearest(first, 0.01), 0);
  map.addKeyScan({third});
  EXPECT_EQ(map.size(), 2u);
  EXPECT_EQ(map.nearest(first, 0.5), -1);  // the first scan left the window
  EXPECT_GE(map.nearest(second, 0.01), 0);
  EXPECT_GE(map.nearest(third, 0.01), 0);
}

TEST(LocalMap2dTest, PointsOnAStraightWallHaveTheWallsNormal) {
  LocalMap2d map(1, 0.01);
  const double angle = 0.3;
  const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d across(-along.y(), along.x());
  map.addKeyScan(wall({1.0, -0.5}, along, 30));
  ASSERT_EQ(map.size(), 30u);
  for (size_t i = 0; i < map.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    ASSERT_TRUE(map.hasNormal(i));
    EXPECT_NEAR(map.normal(i).norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(map.normal(i).dot(across)), 1.0, 1e-9);
  }
}

TEST(LocalMap2dTest, IsolatedPointsAndBlobsHaveNoNormal) {
  LocalMap2d map(1, 0.01);
  Points points;
  // A filled 0.2 m square: spread is the same along both axes.
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) points.push_back({0.05 * i, 0.05 * j});
  const Eigen::Vector2d isolated(5.0, 5.0);
  const Eigen::Vector2d pair_a(-5.0, 5.0), pair_b(-5.0, 5.1);  // two points: too few for a line
  points.push_back(isolated);
  points.push_back(pair_a);
  points.push_back(pair_b);
  map.addKeyScan(points);
  ASSERT_EQ(map.size(), points.size());
  for (size_t i = 0; i < map.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    EXPECT_FALSE(map.hasNormal(i));
  }
}

// A point its key scan marked as a sparse surface sample stays one while the map has too few
// points near it for a normal; with enough, it has a normal like any wall point. Unmarked
// isolated points (a pole) are features.
TEST(LocalMap2dTest, SparseSurfaceSamplesWithoutANormalAreMarked) {
  LocalMap2d map(2, 0.01);
  Points points = wall({0.0, 0.0}, {1.0, 0.0}, 10);                    // dense: a line
  for (int k = 0; k < 4; ++k) points.push_back({0.0, 3.0 + 0.5 * k});  // a sparse wall
  points.push_back({-5.0, 5.0});                                       // a pole
  std::vector<bool> marked(points.size(), true);
  marked.back() = false;
  map.addKeyScan(points, marked);
  ASSERT_EQ(map.size(), points.size());
  auto expectSparseWallMarked = [&map] {
    for (size_t i = 0; i < map.size(); ++i) {
      SCOPED_TRACE("point " + std::to_string(i));
      const bool sparse = map.point(i).x() == 0.0 && map.point(i).y() >= 3.0;
      EXPECT_EQ(map.sparseSurface(i), sparse);
      if (sparse) {
        EXPECT_FALSE(map.hasNormal(i));
      }
    }
  };
  expectSparseWallMarked();
  // The marks stay with their points when others leave the map.
  map.removeIf([](const Eigen::Vector2d& p) { return p.y() == 0.0 && p.x() > 0.2; });
  ASSERT_EQ(map.size(), points.size() - 5);
  expectSparseWallMarked();
  // A second scan samples the sparse wall densely: its points have normals, no sparse samples.
  map.addKeyScan(wall({0.0, 3.0}, {0.0, 1.0}, 31));
  for (size_t i = 0; i < map.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    EXPECT_FALSE(map.sparseSurface(i));
  }
}

// Unmarked scans (the default) have no sparse surface samples, however isolated their points.
TEST(LocalMap2dTest, UnmarkedScansHaveNoSparseSurfaceSamples) {
  LocalMap2d map(1, 0.01);
  map.addKeyScan({{0.0, 0.0}, {0.0, 1.0}, {0.0, 2.0}});
  for (size_t i = 0; i < map.size(); ++i) EXPECT_FALSE(map.sparseSurface(i));
}

TEST(LocalMap2dTest, MovedMapAnswersQueriesLikeTheOriginal) {
  const Points corner = [] {
    Points p = wall({0.0, 0.0}, {1.0, 0.0}, 20);
    const Points side = wall({0.0, 0.05}, {0.0, 1.0}, 20);
    p.insert(p.end(), side.begin(), side.end());
    return p;
  }();
  const Eigen::Vector2d query(0.52, 0.03);
  auto source = std::make_unique<LocalMap2d>(3, 0.02);
  source->addKeyScan(corner);
  const long expected = source->nearest(query, 0.2);
  ASSERT_GE(expected, 0);
  const Eigen::Vector2d expected_point = source->point(expected);

  LocalMap2d moved(std::move(*source));
  source.reset();  // nothing of the original may still be in use
  EXPECT_EQ(moved.size(), corner.size());
  const long found = moved.nearest(query, 0.2);
  ASSERT_GE(found, 0);
  EXPECT_EQ(moved.point(found), expected_point);

  LocalMap2d assigned;
  {
    LocalMap2d temporary = std::move(moved);
    assigned = std::move(temporary);
  }
  const long found_again = assigned.nearest(query, 0.2);
  ASSERT_GE(found_again, 0);
  EXPECT_EQ(assigned.point(found_again), expected_point);
  // Still usable as a local map after the moves.
  assigned.addKeyScan({{3.0, 3.0}});
  const long added = assigned.nearest({3.01, 3.0}, 0.1);
  ASSERT_GE(added, 0);
  EXPECT_EQ(assigned.point(added), Eigen::Vector2d(3.0, 3.0));
}

TEST(VoxelDownsampleTest, KeepsTheFirstPointOfEachVoxelInInputOrder) {
  const Points input = {{0.01, 0.01}, {0.25, 0.0}, {0.04, 0.04}, {0.21, 0.01}, {0.5, 0.5}};
  const Points kept = voxelDownsample(input, 0.1);
  const Points expected = {{0.01, 0.01}, {0.25, 0.0}, {0.5, 0.5}};
  EXPECT_EQ(kept, expected);
}

TEST(VoxelDownsampleTest, VoxelsAreAnchoredAtZeroOnBothSidesOfTheAxes) {
  // Truncation towards zero would merge -0.01 and 0.01 into one voxel; the grid is floor-based.
  const Points kept = voxelDownsample({{-0.01, 0.02}, {0.01, 0.02}, {-0.04, 0.03}}, 0.05);
  const Points expected = {{-0.01, 0.02}, {0.01, 0.02}};
  EXPECT_EQ(kept, expected);
  const Points kept_y = voxelDownsample({{0.02, -0.01}, {0.02, 0.01}}, 0.05);
  EXPECT_EQ(kept_y.size(), 2u);
}

}  // namespace
}  // namespace slamsim::core
