#include "slam_core/io/MapImage.h"

#include <cstdint>
#include <vector>

#include "slam_core/io/PngImage.h"

namespace slamsim::core {

std::string encodeMapPng(const OccupancyRaster& raster) {
  std::vector<std::uint8_t> gray(static_cast<size_t>(raster.width()) * raster.height());
  for (int r = 0; r < raster.height(); ++r) {
    const int image_row = raster.height() - 1 - r;
    for (int c = 0; c < raster.width(); ++c) {
      const OccupancyRaster::Cell cell = raster.at(c, r);
      gray[static_cast<size_t>(image_row) * raster.width() + c] =
          cell == OccupancyRaster::Cell::kOccupied ? 0
          : cell == OccupancyRaster::Cell::kFree   ? 255
                                                   : 205;
    }
  }
  return encodePngGray8(raster.width(), raster.height(), gray);
}

std::string encodeOverlayPng(const OccupancyRaster& estimate, const OccupancyRaster& truth) {
  const int w = truth.width(), h = truth.height();
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3, 255);
  auto nearTruthWall = [&](int c, int r) {
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (truth.contains(c + dc, r + dr) &&
            truth.at(c + dc, r + dr) == OccupancyRaster::Cell::kOccupied)
          return true;
    return false;
  };
  for (int r = 0; r < h; ++r) {
    const double y = truth.cellCenterY(r);
    for (int c = 0; c < w; ++c) {
      const double x = truth.cellCenterX(c);
      std::uint8_t* px = &rgb[(static_cast<size_t>(h - 1 - r) * w + c) * 3];
      const OccupancyRaster::Cell e = estimate.atPoint(x, y);
      if (e == OccupancyRaster::Cell::kOccupied) {
        const bool good = nearTruthWall(c, r);
        px[0] = good ? 220 : 30;
        px[1] = good ? 30 : 60;
        px[2] = good ? 30 : 230;
      } else if (truth.at(c, r) == OccupancyRaster::Cell::kOccupied) {
        px[0] = px[1] = px[2] = 120;
      } else if (e == OccupancyRaster::Cell::kFree) {
        px[0] = 235;
        px[1] = 245;
        px[2] = 235;
      } else {
        px[0] = px[1] = px[2] = 250;
      }
    }
  }
  return encodePngRgb8(w, h, rgb);
}

}  // namespace slamsim::core
