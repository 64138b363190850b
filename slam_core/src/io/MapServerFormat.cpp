#include "slam_core/io/MapServerFormat.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::core {
namespace {

constexpr unsigned char kOccupiedPixel = 0;
constexpr unsigned char kFreePixel = 254;
constexpr unsigned char kUnknownPixel = 205;

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Reads the next whitespace-separated PGM header token, skipping '#' comments.
std::string nextHeaderToken(const std::string& data, size_t& pos) {
  while (pos < data.size()) {
    if (data[pos] == '#') {
      while (pos < data.size() && data[pos] != '\n') ++pos;
    } else if (std::isspace(static_cast<unsigned char>(data[pos]))) {
      ++pos;
    } else {
      break;
    }
  }
  const size_t start = pos;
  while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
  return data.substr(start, pos - start);
}

}  // namespace

void writeMapServer(const std::string& stem, const OccupancyRaster& raster) {
  std::string pgm =
      "P5\n" + std::to_string(raster.width()) + " " + std::to_string(raster.height()) + "\n255\n";
  const size_t header = pgm.size();
  pgm.resize(header + static_cast<size_t>(raster.width()) * raster.height());
  for (int image_row = 0; image_row < raster.height(); ++image_row) {
    const int row = raster.height() - 1 - image_row;
    for (int col = 0; col < raster.width(); ++col) {
      unsigned char pixel = kUnknownPixel;
      switch (raster.at(col, row)) {
        case OccupancyRaster::Cell::kFree:
          pixel = kFreePixel;
          break;
        case OccupancyRaster::Cell::kOccupied:
          pixel = kOccupiedPixel;
          break;
        case OccupancyRaster::Cell::kUnknown:
          pixel = kUnknownPixel;
          break;
      }
      pgm[header + static_cast<size_t>(image_row) * raster.width() + col] =
          static_cast<char>(pixel);
    }
  }
  char yaml[512];
  std::snprintf(yaml, sizeof(yaml),
                "image: %s.pgm\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
                baseName(stem).c_str(), raster.resolution(), raster.originX(), raster.originY());
  writeFileAtomically(stem + ".pgm", pgm);
  writeFileAtomically(stem + ".yaml", yaml);
}

OccupancyRaster readMapServer(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = YAML::Load(readFile(yaml_path));
  } catch (const YAML::Exception& e) {
    throw IoError(yaml_path + ": " + e.what());
  }
  std::string image;
  double resolution = 0.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  bool negate = false;
  try {
    image = yaml["image"].as<std::string>();
    resolution = yaml["resolution"].as<double>();
    origin_x = yaml["origin"][0].as<double>();
    origin_y = yaml["origin"][1].as<double>();
    if (yaml["negate"]) negate = yaml["negate"].as<int>() != 0;
  } catch (const YAML::Exception& e) {
    throw IoError(yaml_path + ": needs image, resolution and origin [x, y, yaw]");
  }
  const std::string image_path = image[0] == '/' ? image : directoryOf(yaml_path) + "/" + image;
  const std::string data = readFile(image_path);
  size_t pos = 0;
  const std::string magic = nextHeaderToken(data, pos);
  const std::string width_text = nextHeaderToken(data, pos);
  const std::string height_text = nextHeaderToken(data, pos);
  const std::string max_text = nextHeaderToken(data, pos);
  if (magic != "P5" || width_text.empty() || height_text.empty() || max_text != "255") {
    throw IoError(image_path + ": not an 8-bit binary PGM (P5, maxval 255)");
  }
  const int width = std::stoi(width_text);
  const int height = std::stoi(height_text);
  ++pos;  // the single whitespace byte after maxval
  if (width <= 0 || height <= 0 ||
      data.size() - pos < static_cast<size_t>(width) * static_cast<size_t>(height)) {
    throw IoError(image_path + ": pixel data shorter than " + width_text + "x" + height_text);
  }
  OccupancyRaster raster(width, height, resolution, origin_x, origin_y);
  for (int image_row = 0; image_row < height; ++image_row) {
    for (int col = 0; col < width; ++col) {
      int pixel = static_cast<unsigned char>(data[pos + image_row * width + col]);
      if (negate) pixel = 255 - pixel;
      // map_server's trinary interpretation: occupancy probability p = (255 - pixel) / 255.
      const double p = (255.0 - pixel) / 255.0;
      OccupancyRaster::Cell cell = OccupancyRaster::Cell::kUnknown;
      if (p > 0.65)
        cell = OccupancyRaster::Cell::kOccupied;
      else if (p < 0.196)
        cell = OccupancyRaster::Cell::kFree;
      raster.set(col, height - 1 - image_row, cell);
    }
  }
  return raster;
}

}  // namespace slamsim::core
