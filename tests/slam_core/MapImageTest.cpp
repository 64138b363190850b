// map.png and overlay.png: which colour each kind of cell gets, and where in the image it lands
// (first image row = highest y).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "slam_core/io/MapImage.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::core {
namespace {

using Cell = OccupancyRaster::Cell;
using Rgb = std::array<int, 3>;

// The overlay's palette, as the header describes it.
constexpr Rgb kHitWall{220, 30, 30};     // estimated occupied within one cell of a true wall
constexpr Rgb kMissedWall{30, 60, 230};  // estimated occupied away from every true wall
constexpr Rgb kTrueWall{120, 120, 120};  // true wall the estimate does not mark occupied
constexpr Rgb kEstimatedFree{235, 245, 235};
constexpr Rgb kUnknown{250, 250, 250};

// Grey value of raster cell (col, row) in a decoded map.png.
int grayAt(const DecodedPng& png, int col, int row) {
  const int image_row = png.height - 1 - row;
  return png.samples[static_cast<size_t>(image_row) * png.width + col];
}

// Colour of floor-plan cell (col, row) in a decoded overlay.png whose map is `map_rows` high
// (the legend strip lies below it).
Rgb rgbAt(const DecodedPng& png, int map_rows, int col, int row) {
  const int image_row = map_rows - 1 - row;
  const size_t at = (static_cast<size_t>(image_row) * png.width + col) * 3;
  return {png.samples[at], png.samples[at + 1], png.samples[at + 2]};
}

TEST(MapImageTest, MapPngIsGrayOccupiedBlackFreeWhiteUnknownGrey) {
  OccupancyRaster raster(3, 2, 0.05, 0.0, 0.0, Cell::kUnknown);
  raster.set(0, 0, Cell::kOccupied);
  raster.set(1, 0, Cell::kFree);
  raster.set(2, 1, Cell::kOccupied);
  const DecodedPng png = decodePng(encodeMapPng(raster));
  ASSERT_EQ(png.width, 3);
  ASSERT_EQ(png.height, 2);
  EXPECT_EQ(png.channels, 1);
  EXPECT_EQ(png.bit_depth, 8);
  // Image rows top to bottom: raster row 1 (highest y) first.
  const std::vector<std::uint16_t> expected = {205, 205, 0,     // row 1
                                               0,   255, 205};  // row 0
  EXPECT_EQ(png.samples, expected);
}

TEST(MapImageTest, MapPngFlipsOnlyRowsNotColumns) {
  OccupancyRaster raster(4, 3, 0.1, -1.0, 5.0, Cell::kFree);
  raster.set(3, 2, Cell::kOccupied);  // highest y, highest x: top-right pixel
  const DecodedPng png = decodePng(encodeMapPng(raster));
  EXPECT_EQ(png.samples[3], 0);  // image row 0, column 3
  EXPECT_EQ(grayAt(png, 3, 2), 0);
  EXPECT_EQ(grayAt(png, 0, 0), 255);
  EXPECT_EQ(grayAt(png, 0, 2), 255);
}

// Truth: 7 x 5 cells of 0.1 m, one wall cell at (1, 2); the estimate on the same frame.
class OverlayTest : public ::testing::Test {
 protected:
  OccupancyRaster truth_{7, 5, 0.1, 0.0, 0.0, Cell::kFree};
  OccupancyRaster estimate_{7, 5, 0.1, 0.0, 0.0, Cell::kUnknown};
  void SetUp() override { truth_.set(1, 2, Cell::kOccupied); }
  DecodedPng render() const { return decodePng(encodeOverlayPng(estimate_, truth_)); }
  Rgb rgbAt(const DecodedPng& png, int col, int row) const {
    return core::rgbAt(png, truth_.height(), col, row);
  }
};

TEST_F(OverlayTest, MapSitsTopLeftAboveALegendInRgb8) {
  const DecodedPng png = render();
  EXPECT_GE(png.width, 7);
  EXPECT_GT(png.height, 5 + 5 * 10);  // five legend lines below the map
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.bit_depth, 8);
}

// Every colour of the map appears in the legend strip as a swatch (with its text beside it).
TEST_F(OverlayTest, LegendShowsEveryColour) {
  const DecodedPng png = render();
  const int legend_top = truth_.height();
  for (const Rgb& colour : {kHitWall, kMissedWall, kTrueWall, kEstimatedFree, kUnknown}) {
    int swatch_pixels = 0;
    for (int r = legend_top; r < png.height; ++r) {
      for (int c = 0; c < png.width; ++c) {
        const size_t at = (static_cast<size_t>(r) * png.width + c) * 3;
        if (Rgb{png.samples[at], png.samples[at + 1], png.samples[at + 2]} == colour) {
          ++swatch_pixels;
        }
      }
    }
    EXPECT_GE(swatch_pixels, 64) << colour[0] << "," << colour[1] << "," << colour[2];
  }
  // Text: dark pixels to the right of the swatches.
  int dark = 0;
  for (int r = legend_top; r < png.height; ++r) {
    for (int c = 20; c < png.width; ++c) {
      if (png.samples[(static_cast<size_t>(r) * png.width + c) * 3] < 100) ++dark;
    }
  }
  EXPECT_GT(dark, 200);
}

TEST_F(OverlayTest, EachKindOfCellGetsItsColour) {
  estimate_.set(1, 2, Cell::kOccupied);  // on the wall
  estimate_.set(2, 3, Cell::kOccupied);  // diagonal neighbour of the wall: within one cell
  estimate_.set(3, 2, Cell::kOccupied);  // two cells away: a wall that is not there
  estimate_.set(5, 0, Cell::kFree);
  const DecodedPng png = render();
  EXPECT_EQ(rgbAt(png, 1, 2), kHitWall);
  EXPECT_EQ(rgbAt(png, 2, 3), kHitWall);
  EXPECT_EQ(rgbAt(png, 3, 2), kMissedWall);
  EXPECT_EQ(rgbAt(png, 5, 0), kEstimatedFree);
  EXPECT_EQ(rgbAt(png, 6, 4), kUnknown);
}

TEST_F(OverlayTest, TrueWallShowsGreyUnlessTheEstimateMarksItOccupied) {
  estimate_.set(1, 2, Cell::kFree);
  EXPECT_EQ(rgbAt(render(), 1, 2), kTrueWall);
  estimate_.set(1, 2, Cell::kUnknown);
  EXPECT_EQ(rgbAt(render(), 1, 2), kTrueWall);
}

TEST_F(OverlayTest, FirstImageRowIsTheHighestY) {
  truth_.set(0, 4, Cell::kOccupied);  // top-left corner of the image
  const DecodedPng png = render();
  EXPECT_EQ(Rgb({png.samples[0], png.samples[1], png.samples[2]}), kTrueWall);
  const size_t bottom_left = static_cast<size_t>(truth_.height() - 1) * png.width * 3;
  EXPECT_EQ(
      Rgb({png.samples[bottom_left], png.samples[bottom_left + 1], png.samples[bottom_left + 2]}),
      kUnknown);
}

TEST(MapImageOverlayTest, EstimateOnAnotherFrameIsSampledAtTheFloorPlanCellCentres) {
  // Truth 4 x 2 cells of 0.1 m from (0, 0). The estimate has 0.2 m cells from (-0.2, 0): its
  // cell (1, 0) covers x in [0, 0.2), i.e. the first two truth columns; beyond x = 0.4 the
  // estimate has no cells and reads as unknown.
  OccupancyRaster truth(4, 2, 0.1, 0.0, 0.0, Cell::kFree);
  OccupancyRaster estimate(3, 1, 0.2, -0.2, 0.0, Cell::kFree);
  estimate.set(1, 0, Cell::kOccupied);
  const DecodedPng png = decodePng(encodeOverlayPng(estimate, truth));
  for (int row = 0; row < 2; ++row) {
    SCOPED_TRACE("row " + std::to_string(row));
    EXPECT_EQ(rgbAt(png, 2, 0, row), kMissedWall);
    EXPECT_EQ(rgbAt(png, 2, 1, row), kMissedWall);
    EXPECT_EQ(rgbAt(png, 2, 2, row), kEstimatedFree);
    EXPECT_EQ(rgbAt(png, 2, 3, row), kEstimatedFree);
  }
  OccupancyRaster wider_truth(6, 1, 0.1, 0.0, 0.0, Cell::kFree);
  const DecodedPng wide = decodePng(encodeOverlayPng(estimate, wider_truth));
  EXPECT_EQ(rgbAt(wide, 1, 3, 0), kEstimatedFree);
  EXPECT_EQ(rgbAt(wide, 1, 4, 0), kUnknown);  // x = 0.45: outside the estimate
  EXPECT_EQ(rgbAt(wide, 1, 5, 0), kUnknown);
}

}  // namespace
}  // namespace slamsim::core
