#include "slam_core/rbpf/SharedTileMap.h"

#include <algorithm>
#include <cmath>

#include "slam_core/mapping/GridRay.h"

namespace slamsim::core {
namespace {

constexpr int kMask = SharedTileMap::kTileSize - 1;
// Tiles added beyond the one asked for when the map grows, so a growing map re-lays out rarely.
constexpr int kGrowthMargin = 4;

int tileOf(int cell) { return cell >> SharedTileMap::kTileBits; }  // floor for negatives too

}  // namespace

std::shared_ptr<SharedTileMap::Tile>* SharedTileMap::slot(int tile_col, int tile_row) {
  const int c = tile_col - tile_col0_, r = tile_row - tile_row0_;
  if (c < 0 || r < 0 || c >= tile_cols_ || r >= tile_rows_) return nullptr;
  return &tiles_[static_cast<size_t>(r) * tile_cols_ + c];
}

void SharedTileMap::growToHold(int tile_col, int tile_row) {
  int col0 = tile_col0_, row0 = tile_row0_, cols = tile_cols_, rows = tile_rows_;
  if (cols == 0) {
    col0 = tile_col - kGrowthMargin;
    row0 = tile_row - kGrowthMargin;
    cols = rows = 2 * kGrowthMargin + 1;
  } else {
    const int col1 =
        std::max(col0 + cols, tile_col + 1 + kGrowthMargin * (tile_col >= col0 + cols));
    const int row1 =
        std::max(row0 + rows, tile_row + 1 + kGrowthMargin * (tile_row >= row0 + rows));
    col0 = std::min(col0, tile_col - kGrowthMargin * (tile_col < col0));
    row0 = std::min(row0, tile_row - kGrowthMargin * (tile_row < row0));
    cols = col1 - col0;
    rows = row1 - row0;
  }
  std::vector<std::shared_ptr<Tile>> grown(static_cast<size_t>(cols) * rows);
  for (int r = 0; r < tile_rows_; ++r) {
    for (int c = 0; c < tile_cols_; ++c) {
      grown[static_cast<size_t>(r + tile_row0_ - row0) * cols + (c + tile_col0_ - col0)] =
          std::move(tiles_[static_cast<size_t>(r) * tile_cols_ + c]);
    }
  }
  tiles_ = std::move(grown);
  tile_col0_ = col0;
  tile_row0_ = row0;
  tile_cols_ = cols;
  tile_rows_ = rows;
}

HitCell& SharedTileMap::edit(int col, int row) {
  std::shared_ptr<Tile>* s = slot(tileOf(col), tileOf(row));
  if (!s) {
    growToHold(tileOf(col), tileOf(row));
    s = slot(tileOf(col), tileOf(row));
  }
  if (!*s) {
    *s = std::make_shared<Tile>();
  } else if (s->use_count() > 1) {
    *s = std::make_shared<Tile>(**s);  // copy on write: the other holders keep the old tile
  }
  return (**s)[(row & kMask) * kTileSize + (col & kMask)];
}

void SharedTileMap::addBeam(double from_x, double from_y, double to_x, double to_y, bool hit) {
  const int x1 = cellOf(to_x), y1 = cellOf(to_y);
  for (GridRay ray(cellOf(from_x), cellOf(from_y), x1, y1); !ray.done(); ray.next()) {
    ++edit(ray.col(), ray.row()).visits;
  }
  HitCell& end = edit(x1, y1);
  ++end.visits;
  if (!hit) return;
  ++end.hits;
  end.sum_x += static_cast<float>(to_x);
  end.sum_y += static_cast<float>(to_y);
}

OccupancyRaster SharedTileMap::toRaster(double occupied_above) const {
  int min_tc = tile_cols_, max_tc = -1, min_tr = tile_rows_, max_tr = -1;
  for (int r = 0; r < tile_rows_; ++r) {
    for (int c = 0; c < tile_cols_; ++c) {
      if (!tiles_[static_cast<size_t>(r) * tile_cols_ + c]) continue;
      min_tc = std::min(min_tc, c);
      max_tc = std::max(max_tc, c);
      min_tr = std::min(min_tr, r);
      max_tr = std::max(max_tr, r);
    }
  }
  if (max_tc < 0) return OccupancyRaster();
  const int col0 = (tile_col0_ + min_tc) * kTileSize, row0 = (tile_row0_ + min_tr) * kTileSize;
  OccupancyRaster raster((max_tc - min_tc + 1) * kTileSize, (max_tr - min_tr + 1) * kTileSize,
                         resolution_, col0 * resolution_, row0 * resolution_);
  for (int row = 0; row < raster.height(); ++row) {
    for (int col = 0; col < raster.width(); ++col) {
      const HitCell* cell = find(col0 + col, row0 + row);
      if (!cell || cell->visits == 0) continue;
      raster.set(col, row,
                 cell->occupancy() > occupied_above ? OccupancyRaster::Cell::kOccupied
                                                    : OccupancyRaster::Cell::kFree);
    }
  }
  return raster;
}

void SharedTileMap::forEachTile(const std::function<void(const Tile*)>& visit) const {
  for (const std::shared_ptr<Tile>& tile : tiles_) {
    if (tile) visit(tile.get());
  }
}

}  // namespace slamsim::core
