#pragma once

#include <cstdint>
#include <string>

#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::core {

// The grey a map image shows a cell in: occupied black, free white, unknown 205 (map_server's
// grey).
std::uint8_t mapCellShade(OccupancyRaster::Cell cell);

// map.png: the raster as an 8-bit grey image (occupied black, free white, unknown grey),
// first row = highest y, like the PGM.
std::string encodeMapPng(const OccupancyRaster& raster);
// overlay.png: the estimated map over the ground-truth floor plan on the floor plan's cells:
// ground-truth walls grey, estimated occupied cells red where they hit a wall (within one
// cell) and blue where they do not, estimated free space light; a legend strip below the map
// names each colour (the canvas is at least as wide as the legend; the map keeps the top-left
// pixels).
std::string encodeOverlayPng(const OccupancyRaster& estimate, const OccupancyRaster& truth);

}  // namespace slamsim::core
