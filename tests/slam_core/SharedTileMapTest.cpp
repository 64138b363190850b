// The particles' copy-on-write tile map: a copy shares every tile until one side writes, a
// write never shows in the other map, and beams mark the cells GMapping counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>
#include <vector>

#include "slam_core/rbpf/SharedTileMap.h"

namespace slamsim::core {
namespace {

using Tile = SharedTileMap::Tile;

std::set<const Tile*> tilesOf(const SharedTileMap& map) {
  std::set<const Tile*> tiles;
  map.forEachTile([&](const Tile* t) { tiles.insert(t); });
  return tiles;
}

size_t distinctTiles(const SharedTileMap& a, const SharedTileMap& b) {
  std::set<const Tile*> all = tilesOf(a);
  const std::set<const Tile*> other = tilesOf(b);
  all.insert(other.begin(), other.end());
  return all.size();
}

// Every visited cell of a map, with its counts, for comparing a map before and after.
std::vector<std::pair<std::pair<int, int>, std::pair<unsigned, unsigned>>> visitedCells(
    const SharedTileMap& map, int from, int to) {
  std::vector<std::pair<std::pair<int, int>, std::pair<unsigned, unsigned>>> out;
  for (int row = from; row < to; ++row) {
    for (int col = from; col < to; ++col) {
      const HitCell* c = map.find(col, row);
      if (c && c->visits) out.push_back({{col, row}, {c->hits, c->visits}});
    }
  }
  return out;
}

TEST(SharedTileMapTest, UnwrittenCellsAreAbsent) {
  SharedTileMap map(0.05);
  EXPECT_EQ(map.find(0, 0), nullptr);
  EXPECT_EQ(map.findTile(0, 0), nullptr);
  map.edit(3, 4).visits = 2;
  ASSERT_NE(map.find(3, 4), nullptr);
  EXPECT_EQ(map.find(3, 4)->visits, 2u);
  // The rest of that tile exists, empty; a tile never written does not.
  ASSERT_NE(map.find(31, 31), nullptr);
  EXPECT_EQ(map.find(31, 31)->visits, 0u);
  EXPECT_EQ(map.find(32, 0), nullptr);
  EXPECT_EQ(map.find(-1, 0), nullptr);
  EXPECT_EQ(map.find(100000, -100000), nullptr);
}

TEST(SharedTileMapTest, WriteToACopyLeavesTheOriginal) {
  SharedTileMap original(0.05);
  original.edit(3, 4).hits = 1;
  original.edit(3, 4).visits = 2;
  SharedTileMap copy = original;
  copy.edit(3, 4).hits = 7;
  EXPECT_EQ(original.find(3, 4)->hits, 1u);
  EXPECT_EQ(copy.find(3, 4)->hits, 7u);
  EXPECT_EQ(copy.find(3, 4)->visits, 2u);  // the copied tile kept the old contents

  // And the other way round.
  original.edit(3, 5).visits = 9;
  EXPECT_EQ(original.find(3, 5)->visits, 9u);
  EXPECT_EQ(copy.find(3, 5)->visits, 0u);
}

TEST(SharedTileMapTest, BeamIntoACopyLeavesTheOriginal) {
  SharedTileMap original(0.05);
  original.addBeam(0.1, 0.1, 1.3, 0.7);
  original.addBeam(0.1, 0.1, -0.9, 1.9);
  const auto before = visitedCells(original, -64, 64);
  SharedTileMap copy = original;
  copy.addBeam(0.1, 0.1, 1.3, 0.7);
  copy.addBeam(-0.5, -0.5, 2.5, 0.3);
  EXPECT_EQ(visitedCells(original, -64, 64), before);
  EXPECT_NE(visitedCells(copy, -64, 64), before);
  EXPECT_EQ(copy.find(original.cellOf(1.3), original.cellOf(0.7))->hits, 2u);
  EXPECT_EQ(original.find(original.cellOf(1.3), original.cellOf(0.7))->hits, 1u);
}

// A copy holds the same tiles; a write copies only the tile it touches, once.
TEST(SharedTileMapTest, UntouchedTilesStayShared) {
  SharedTileMap a(0.05);
  a.edit(0, 0).visits = 1;
  a.edit(40, 0).visits = 1;  // tile (1, 0)
  a.edit(0, 40).visits = 1;  // tile (0, 1)
  SharedTileMap b = a;
  EXPECT_EQ(tilesOf(a).size(), 3u);
  EXPECT_EQ(distinctTiles(a, b), 3u);

  const Tile* shared_origin_tile = a.findTile(0, 0);
  b.edit(1, 1).hits = 1;
  EXPECT_EQ(distinctTiles(a, b), 4u);  // 3 + 3 held, 4 distinct
  EXPECT_EQ(a.findTile(0, 0), shared_origin_tile);
  EXPECT_NE(b.findTile(0, 0), shared_origin_tile);
  EXPECT_EQ(b.findTile(40, 0), a.findTile(40, 0));
  EXPECT_EQ(b.findTile(0, 40), a.findTile(0, 40));

  // The copied tile is b's own now: a second write does not copy it again.
  const Tile* own = b.findTile(0, 0);
  b.edit(2, 2).hits = 1;
  EXPECT_EQ(b.findTile(0, 0), own);
  EXPECT_EQ(distinctTiles(a, b), 4u);
}

TEST(SharedTileMapTest, TileIsWrittenInPlaceOnceNoCopyHoldsIt) {
  SharedTileMap a(0.05);
  a.edit(5, 5).visits = 1;
  const Tile* tile = a.findTile(5, 5);
  a.edit(6, 6).visits = 1;
  EXPECT_EQ(a.findTile(5, 5), tile);
  {
    const SharedTileMap copy = a;
    EXPECT_EQ(copy.findTile(5, 5), tile);
  }
  a.edit(7, 7).visits = 1;  // the copy is gone: no copy on write
  EXPECT_EQ(a.findTile(5, 5), tile);
}

// Cells far apart in every direction, negative ones included: the map grows to hold them
// and keeps what it held.
TEST(SharedTileMapTest, GrowsInEveryDirectionAndKeepsItsCells) {
  SharedTileMap map(0.05);
  const std::vector<std::pair<int, int>> cells = {
      {0, 0},      {-1, -1},    {31, 32},     {-33, 5}, {700, -20},
      {-5000, 37}, {12, -3000}, {4999, 2999}, {-1, 0},  {0, -1}};
  for (size_t i = 0; i < cells.size(); ++i) {
    HitCell& c = map.edit(cells[i].first, cells[i].second);
    c.hits = static_cast<unsigned>(i + 1);
    c.visits = static_cast<unsigned>(10 * (i + 1));
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    const HitCell* c = map.find(cells[i].first, cells[i].second);
    ASSERT_NE(c, nullptr) << i;
    EXPECT_EQ(c->hits, i + 1) << i;
    EXPECT_EQ(c->visits, 10 * (i + 1)) << i;
  }
  // Neighbours in the same tiles are there and empty; far from every write, nothing.
  EXPECT_EQ(map.find(-2, -2)->visits, 0u);
  EXPECT_EQ(map.find(-2500, 1500), nullptr);
}

// Cell c covers [c r, (c + 1) r): borders on multiples of the resolution, as the floor plans'.
TEST(SharedTileMapTest, CellOfIsAFloor) {
  const SharedTileMap map(0.05);
  EXPECT_EQ(map.cellOf(0.001), 0);
  EXPECT_EQ(map.cellOf(0.049), 0);
  EXPECT_EQ(map.cellOf(0.051), 1);
  EXPECT_EQ(map.cellOf(-0.001), -1);
  EXPECT_EQ(map.cellOf(-0.051), -2);
  EXPECT_DOUBLE_EQ(map.cellCenter(-1), -0.025);
}

// Along a row: every cell from the start to the end visited once, a hit only at the end,
// with the hit point's coordinates summed there.
TEST(SharedTileMapTest, BeamVisitsTheLineAndHitsTheEnd) {
  SharedTileMap map(0.05);
  map.addBeam(0.025, 0.025, 1.03, 0.02);
  for (int col = 0; col <= 20; ++col) {
    const HitCell* c = map.find(col, 0);
    ASSERT_NE(c, nullptr) << col;
    EXPECT_EQ(c->visits, 1u) << col;
    EXPECT_EQ(c->hits, col == 20 ? 1u : 0u) << col;
  }
  EXPECT_FLOAT_EQ(map.find(20, 0)->sum_x, 1.03f);
  EXPECT_FLOAT_EQ(map.find(20, 0)->sum_y, 0.02f);
  EXPECT_EQ(map.find(21, 0)->visits, 0u);
  EXPECT_EQ(map.find(10, 1)->visits, 0u);

  // A second return in the same end cell: the sums give the mean surface point.
  map.addBeam(0.025, 0.025, 1.01, 0.04);
  const HitCell* end = map.find(20, 0);
  EXPECT_EQ(end->hits, 2u);
  EXPECT_EQ(end->visits, 2u);
  EXPECT_NEAR(end->sum_x / end->hits, 1.02, 1e-6);
  EXPECT_NEAR(end->sum_y / end->hits, 0.03, 1e-6);
  EXPECT_DOUBLE_EQ(end->occupancy(), 1.0);
}

// A slanted beam crossing into negative cells: an 8-connected line of max(|dcol|, |drow|) + 1
// cells, each within a cell of the straight segment between the two cell centres.
TEST(SharedTileMapTest, SlantedBeamIsAConnectedLineOfCells) {
  SharedTileMap map(0.05);
  const double fx = 0.31, fy = -0.12, tx = -0.93, ty = 0.57;
  map.addBeam(fx, fy, tx, ty);
  const int c0 = map.cellOf(fx), r0 = map.cellOf(fy), c1 = map.cellOf(tx), r1 = map.cellOf(ty);
  int visited = 0;
  for (int row = -40; row < 40; ++row) {
    for (int col = -40; col < 40; ++col) {
      const HitCell* c = map.find(col, row);
      if (!c || !c->visits) continue;
      ++visited;
      EXPECT_EQ(c->visits, 1u);
      EXPECT_EQ(c->hits, (col == c1 && row == r1) ? 1u : 0u);
      // Distance (in cells) from the segment between the end cells' centres.
      const double ex = c1 - c0, ey = r1 - r0;
      const double cross = std::abs((col - c0) * ey - (row - r0) * ex) / std::hypot(ex, ey);
      EXPECT_LT(cross, 1.0) << col << "," << row;
    }
  }
  EXPECT_EQ(visited, std::max(std::abs(c1 - c0), std::abs(r1 - r0)) + 1);
  EXPECT_EQ(map.find(c0, r0)->visits, 1u);
  EXPECT_EQ(map.find(c1, r1)->visits, 1u);
}

// A beam cut at the usable range saw free space only: its end is visited, not hit.
TEST(SharedTileMapTest, BeamWithoutReturnAddsNoHit) {
  SharedTileMap map(0.05);
  map.addBeam(0.025, 0.025, 0.525, 0.025, false);
  const HitCell* end = map.find(10, 0);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->visits, 1u);
  EXPECT_EQ(end->hits, 0u);
  EXPECT_EQ(end->sum_x, 0.0f);
  EXPECT_EQ(end->sum_y, 0.0f);
  EXPECT_DOUBLE_EQ(end->occupancy(), 0.0);
}

TEST(SharedTileMapTest, HitCellOccupancy) {
  EXPECT_DOUBLE_EQ(HitCell{}.occupancy(), -1.0);
  HitCell c;
  c.hits = 1;
  c.visits = 4;
  EXPECT_DOUBLE_EQ(c.occupancy(), 0.25);
}

TEST(SharedTileMapTest, RasterShowsOccupiedFreeAndUnknown) {
  SharedTileMap map(0.05);
  map.addBeam(0.025, 0.025, 1.025, 0.025);
  const OccupancyRaster raster = map.toRaster(0.25);
  // The raster covers whole tiles: tile (0, 0) here, 32 x 32 cells from the origin.
  EXPECT_EQ(raster.width(), 32);
  EXPECT_EQ(raster.height(), 32);
  EXPECT_DOUBLE_EQ(raster.originX(), 0.0);
  EXPECT_DOUBLE_EQ(raster.originY(), 0.0);
  EXPECT_DOUBLE_EQ(raster.resolution(), 0.05);
  EXPECT_EQ(raster.atPoint(1.025, 0.025), OccupancyRaster::Cell::kOccupied);
  EXPECT_EQ(raster.atPoint(0.025, 0.025), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(raster.atPoint(0.525, 0.025), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(raster.atPoint(0.525, 0.525), OccupancyRaster::Cell::kUnknown);
  EXPECT_EQ(raster.atPoint(1.075, 0.025), OccupancyRaster::Cell::kUnknown);
}

// "Occupied above": a cell at exactly the threshold is free.
TEST(SharedTileMapTest, RasterThresholdIsStrict) {
  SharedTileMap map(0.05);
  HitCell& c = map.edit(2, 3);
  c.hits = 1;
  c.visits = 4;
  EXPECT_EQ(map.toRaster(0.25).at(2, 3), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(map.toRaster(0.2).at(2, 3), OccupancyRaster::Cell::kOccupied);
}

// Tiles at negative coordinates and gaps: the raster spans the written tiles' bounding box,
// tile aligned; a tile never written inside it is unknown.
TEST(SharedTileMapTest, RasterSpansTheWrittenTiles) {
  SharedTileMap map(0.1);
  map.edit(-1, -1).visits = 1;  // tile (-1, -1)
  map.edit(64, 40).visits = 1;  // tile (2, 1)
  map.edit(64, 40).hits = 1;
  const OccupancyRaster raster = map.toRaster(0.25);
  EXPECT_EQ(raster.width(), 4 * 32);
  EXPECT_EQ(raster.height(), 3 * 32);
  EXPECT_NEAR(raster.originX(), -3.2, 1e-12);
  EXPECT_NEAR(raster.originY(), -3.2, 1e-12);
  EXPECT_EQ(raster.atPoint(-0.05, -0.05), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(raster.atPoint(6.45, 4.05), OccupancyRaster::Cell::kOccupied);
  EXPECT_EQ(raster.atPoint(1.0, 1.0), OccupancyRaster::Cell::kUnknown);
}

TEST(SharedTileMapTest, EmptyMapGivesAnEmptyRaster) {
  const OccupancyRaster raster = SharedTileMap(0.05).toRaster(0.25);
  EXPECT_EQ(raster.width(), 0);
  EXPECT_EQ(raster.height(), 0);
}

}  // namespace
}  // namespace slamsim::core
