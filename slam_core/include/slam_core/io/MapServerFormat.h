#pragma once

#include <string>

#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::core {

// ROS map_server files: an 8-bit binary PGM (P5, occupied 0, free 254, unknown 205, first
// image row = highest y) and a YAML side file with image, resolution, origin and thresholds.
// `stem` is the path without extension; both files are written atomically.
void writeMapServer(const std::string& stem, const OccupancyRaster& raster);
// Reads `yaml_path` and the image it names (relative to the YAML's directory), honouring
// negate and the two thresholds. Throws config::ConfigError naming the YAML's line for a bad
// key, IoError naming the image for a bad PGM.
OccupancyRaster readMapServer(const std::string& yaml_path);

}  // namespace slamsim::core
