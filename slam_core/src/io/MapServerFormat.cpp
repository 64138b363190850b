#include "slam_core/io/MapServerFormat.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "config/ConfigNode.h"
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
  using config::ConfigNode;
  using config::Range;
  const ConfigNode yaml = ConfigNode::loadFile(yaml_path, {});
  const std::string image = yaml.requireString("image");
  if (image.empty()) yaml.fail("image", "must name the PGM file");
  const double resolution = yaml.requireDouble("resolution", Range::positive());
  if (!yaml.has("origin")) yaml.fail("origin", "missing required key");
  const std::vector<double> origin = yaml.getNumbers("origin", {}, 3);
  // OccupancyRaster has no rotation; a rotated map would be read as if it were not.
  if (origin[2] != 0.0) yaml.fail("origin", "a rotated map (yaw != 0) is not supported");
  const bool negate = yaml.getInt("negate", 0, Range::closed(0, 1)) != 0;
  const double occupied_thresh = yaml.getDouble("occupied_thresh", 0.65, Range::closed(0.0, 1.0));
  const double free_thresh = yaml.getDouble("free_thresh", 0.196, Range::closed(0.0, 1.0));
  if (free_thresh >= occupied_thresh) {
    yaml.fail("free_thresh", "must be below occupied_thresh");
  }
  yaml.getString("mode", "trinary", {"trinary"});
  yaml.done();

  const std::string image_path = image[0] == '/' ? image : directoryOf(yaml_path) + "/" + image;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image_path, ec)) {
    yaml.fail("image", "no file '" + image_path + "'");
  }
  const std::string data = readFile(image_path);
  size_t pos = 0;
  const std::string magic = nextHeaderToken(data, pos);
  const std::string width_text = nextHeaderToken(data, pos);
  const std::string height_text = nextHeaderToken(data, pos);
  const std::string max_text = nextHeaderToken(data, pos);
  if (magic != "P5" || max_text != "255") {
    throw IoError(image_path + ": not an 8-bit binary PGM (P5, maxval 255)");
  }
  // Sizes as digits only, and small enough that width * height cannot overflow.
  constexpr size_t kMaxSide = 1000000;
  auto side = [&](const std::string& text) {
    if (text.empty() || text.size() > 7 ||
        text.find_first_not_of("0123456789") != std::string::npos || std::stoul(text) == 0 ||
        std::stoul(text) > kMaxSide) {
      throw IoError(image_path + ": PGM header: width and height must be whole numbers in [1, " +
                    std::to_string(kMaxSide) + "], got '" + width_text + " " + height_text + "'");
    }
    return static_cast<int>(std::stoul(text));
  };
  const int width = side(width_text);
  const int height = side(height_text);
  ++pos;  // the single whitespace byte after maxval
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (pos > data.size() || data.size() - pos < pixels) {
    throw IoError(image_path + ": pixel data shorter than " + width_text + "x" + height_text);
  }
  OccupancyRaster raster(width, height, resolution, origin[0], origin[1]);
  for (int image_row = 0; image_row < height; ++image_row) {
    for (int col = 0; col < width; ++col) {
      int pixel =
          static_cast<unsigned char>(data[pos + static_cast<size_t>(image_row) * width + col]);
      if (negate) pixel = 255 - pixel;
      // map_server's trinary interpretation: occupancy probability p = (255 - pixel) / 255.
      const double p = (255.0 - pixel) / 255.0;
      OccupancyRaster::Cell cell = OccupancyRaster::Cell::kUnknown;
      if (p > occupied_thresh)
        cell = OccupancyRaster::Cell::kOccupied;
      else if (p < free_thresh)
        cell = OccupancyRaster::Cell::kFree;
      raster.set(col, height - 1 - image_row, cell);
    }
  }
  return raster;
}

}  // namespace slamsim::core
