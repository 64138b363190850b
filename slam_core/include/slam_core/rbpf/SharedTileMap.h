#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::core {

// One cell of a particle's map, as GMapping keeps it: how many beams ended in it (hits) and
// how many reached it at all (visits), and the sum of the hit points, whose mean places the
// surface inside the cell more finely than the cell size.
struct HitCell {
  std::uint32_t hits = 0;
  std::uint32_t visits = 0;
  float sum_x = 0.0f;
  float sum_y = 0.0f;

  // hits / visits, or -1 for a cell no beam reached.
  double occupancy() const { return visits ? static_cast<double>(hits) / visits : -1.0; }
};

// A particle's occupancy map in 32 x 32-cell tiles held by shared pointers. Copying a map
// copies only the pointers, so the particles that resampling duplicates share every tile; a
// write to a shared tile first copies that tile (copy on write), so a write never shows in
// another particle's map. N particles cost one map plus the tiles each changed since they
// parted.
class SharedTileMap {
 public:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;
  using Tile = std::array<HitCell, kTileSize * kTileSize>;

  explicit SharedTileMap(double resolution = 0.05)
      : resolution_(resolution), cells_per_metre_(1.0 / resolution) {}

  double resolution() const { return resolution_; }
  // The cell holding a world coordinate.
  int cellOf(double v) const { return static_cast<int>(std::floor(v * cells_per_metre_)); }
  double cellCenter(int c) const { return (c + 0.5) * resolution_; }

  // The cell, or nullptr where no tile was ever written. Inline: scan matching calls it for
  // every beam, kernel cell and candidate pose.
  const HitCell* find(int col, int row) const {
    const Tile* tile = findTile(col, row);
    if (!tile) return nullptr;
    return &(*tile)[(row & (kTileSize - 1)) * kTileSize + (col & (kTileSize - 1))];
  }
  // The tile holding a cell, or nullptr where none was ever written.
  const Tile* findTile(int col, int row) const {
    const int c = (col >> kTileBits) - tile_col0_, r = (row >> kTileBits) - tile_row0_;
    if (c < 0 || r < 0 || c >= tile_cols_ || r >= tile_rows_) return nullptr;
    return tiles_[static_cast<size_t>(r) * tile_cols_ + c].get();
  }
  // The cell for writing: grows the map, creates the tile, or copies it if it is shared.
  HitCell& edit(int col, int row);

  // A beam from `from` to `to` (world coordinates): every cell the Bresenham line crosses is
  // visited; the end cell too, and hit when the beam returned there (not when it was cut at
  // the usable range).
  void addBeam(double from_x, double from_y, double to_x, double to_y, bool hit = true);

  // Occupied where occupancy > `occupied_above`, free where it is at most that and visited,
  // unknown elsewhere; covers every tile written.
  OccupancyRaster toRaster(double occupied_above) const;
  // Each tile this map holds, once (for counting memory shared between maps).
  void forEachTile(const std::function<void(const Tile*)>& visit) const;
  static constexpr size_t kTileBytes = sizeof(Tile);

 private:
  void growToHold(int tile_col, int tile_row);
  std::shared_ptr<Tile>* slot(int tile_col, int tile_row);

  double resolution_;
  double cells_per_metre_;
  int tile_col0_ = 0, tile_row0_ = 0, tile_cols_ = 0, tile_rows_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;  // row-major, tile_cols_ x tile_rows_
};

}  // namespace slamsim::core
