#include "slam_core/io/MapImage.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "slam_core/io/PngImage.h"

namespace slamsim::core {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

// The overlay's colours, in the order its legend lists them.
constexpr Rgb kMatchedWall{220, 30, 30};
constexpr Rgb kSpuriousWall{30, 60, 230};
constexpr Rgb kMissedWall{120, 120, 120};
constexpr Rgb kMappedFree{235, 245, 235};
constexpr Rgb kUnknown{250, 250, 250};

struct LegendEntry {
  Rgb colour;
  const char* text;
};
constexpr LegendEntry kLegend[] = {
    {kMatchedWall, "map wall on a floor-plan wall (1 cell)"},
    {kSpuriousWall, "map wall where the plan has none"},
    {kMissedWall, "floor-plan wall the map lacks"},
    {kMappedFree, "free in the map"},
    {kUnknown, "unknown to the map"},
};

constexpr int kLegendRow = 16;     // px per legend line
constexpr int kLegendWidth = 280;  // px the longest line needs
constexpr int kSwatch = 10;        // px

// The map image (top rows) with a legend strip below it, on a canvas wide enough for the
// legend's text; the map keeps its pixel coordinates (column c, image row r).
std::vector<std::uint8_t> withLegend(const std::vector<std::uint8_t>& map_rgb, int w, int h,
                                     int& canvas_w, int& canvas_h) {
  canvas_w = std::max(w, kLegendWidth);
  const int legend_h = kLegendRow * static_cast<int>(std::size(kLegend)) + 6;
  canvas_h = h + legend_h;
  cv::Mat canvas(canvas_h, canvas_w, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Mat map(h, w, CV_8UC3, const_cast<std::uint8_t*>(map_rgb.data()));
  map.copyTo(canvas(cv::Rect(0, 0, w, h)));
  cv::line(canvas, {0, h}, {canvas_w - 1, h}, cv::Scalar(0, 0, 0));
  int y = h + 4;
  for (const LegendEntry& e : kLegend) {
    const cv::Scalar colour(e.colour[0], e.colour[1], e.colour[2]);  // the canvas is RGB
    cv::rectangle(canvas, cv::Rect(4, y + 2, kSwatch, kSwatch), colour, cv::FILLED);
    cv::rectangle(canvas, cv::Rect(4, y + 2, kSwatch, kSwatch), cv::Scalar(0, 0, 0));
    cv::putText(canvas, e.text, {4 + kSwatch + 6, y + kSwatch + 1}, cv::FONT_HERSHEY_SIMPLEX, 0.35,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += kLegendRow;
  }
  return std::vector<std::uint8_t>(canvas.data, canvas.data + canvas.total() * 3);
}

void paint(std::uint8_t* px, const Rgb& colour) { std::copy(colour.begin(), colour.end(), px); }

}  // namespace

std::uint8_t mapCellShade(OccupancyRaster::Cell cell) {
  return cell == OccupancyRaster::Cell::kOccupied ? 0
         : cell == OccupancyRaster::Cell::kFree   ? 255
                                                  : 205;
}

std::string encodeMapPng(const OccupancyRaster& raster) {
  std::vector<std::uint8_t> gray(static_cast<size_t>(raster.width()) * raster.height());
  for (int r = 0; r < raster.height(); ++r) {
    const int image_row = raster.height() - 1 - r;
    for (int c = 0; c < raster.width(); ++c) {
      gray[static_cast<size_t>(image_row) * raster.width() + c] = mapCellShade(raster.at(c, r));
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
        paint(px, nearTruthWall(c, r) ? kMatchedWall : kSpuriousWall);
      } else if (truth.at(c, r) == OccupancyRaster::Cell::kOccupied) {
        paint(px, kMissedWall);
      } else if (e == OccupancyRaster::Cell::kFree) {
        paint(px, kMappedFree);
      } else {
        paint(px, kUnknown);
      }
    }
  }
  int canvas_w = 0, canvas_h = 0;
  const std::vector<std::uint8_t> canvas = withLegend(rgb, w, h, canvas_w, canvas_h);
  return encodePngRgb8(canvas_w, canvas_h, canvas);
}

}  // namespace slamsim::core
