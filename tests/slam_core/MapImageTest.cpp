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

Rgb rgbAt(const DecodedPng& png, int col, int row) {
  const int image_row = png.height - 1 - row;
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
};

TEST_F(OverlayTest, ImageHasTheFloorPlansSizeInRgb8) {
  const DecodedPng png = render();
  EXPECT_EQ(png.width, 7);
  EXPECT_EQ(png.height, 5);
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.bit_depth, 8);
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
  const size_t bottom_left = static_cast<size_t>(png.height - 1) * png.width * 3;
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
  ASSERT_EQ(png.width, 4);
  for (int row = 0; row < 2; ++row) {
    SCOPED_TRACE("row " + std::to_string(row));
    EXPECT_EQ(rgbAt(png, 0, row), kMissedWall);
    EXPECT_EQ(rgbAt(png, 1, row), kMissedWall);
    EXPECT_EQ(rgbAt(png, 2, row), kEstimatedFree);
    EXPECT_EQ(rgbAt(png, 3, row), kEstimatedFree);
  }
  OccupancyRaster wider_truth(6, 1, 0.1, 0.0, 0.0, Cell::kFree);
  const DecodedPng wide = decodePng(encodeOverlayPng(estimate, wider_truth));
  EXPECT_EQ(rgbAt(wide, 3, 0), kEstimatedFree);
  EXPECT_EQ(rgbAt(wide, 4, 0), kUnknown);  // x = 0.45: outside the estimate
  EXPECT_EQ(rgbAt(wide, 5, 0), kUnknown);
}

}  // namespace
}  // namespace slamsim::core
