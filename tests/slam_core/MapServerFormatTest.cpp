#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::core {
namespace {

TEST(MapServerFormatTest, RoundTripKeepsEveryCellAndTheFrame) {
  OccupancyRaster raster(7, 5, 0.05, -1.0, 2.5, OccupancyRaster::Cell::kFree);
  raster.set(0, 0, OccupancyRaster::Cell::kOccupied);  // lowest row, first column
  raster.set(6, 4, OccupancyRaster::Cell::kUnknown);
  raster.set(3, 2, OccupancyRaster::Cell::kOccupied);
  const std::string stem = ::testing::TempDir() + "/map_round_trip";
  writeMapServer(stem, raster);
  const OccupancyRaster back = readMapServer(stem + ".yaml");
  EXPECT_TRUE(back == raster);
}

TEST(MapServerFormatTest, FirstImageRowIsTheHighestY) {
  OccupancyRaster raster(2, 2, 0.1, 0.0, 0.0, OccupancyRaster::Cell::kFree);
  raster.set(0, 1, OccupancyRaster::Cell::kOccupied);  // top-left in the image
  const std::string stem = ::testing::TempDir() + "/map_orientation";
  writeMapServer(stem, raster);
  const std::string pgm = readFile(stem + ".pgm");
  const std::string pixels = pgm.substr(pgm.size() - 4);
  EXPECT_EQ(static_cast<unsigned char>(pixels[0]), 0);    // occupied
  EXPECT_EQ(static_cast<unsigned char>(pixels[1]), 254);  // free
  EXPECT_NE(readFile(stem + ".yaml").find("image: map_orientation.pgm"), std::string::npos);
}

TEST(MapServerFormatTest, TruncatedImageIsRejected) {
  const std::string dir = ::testing::TempDir();
  writeFileAtomically(dir + "/short.pgm", "P5\n10 10\n255\nabc");
  writeFileAtomically(dir + "/short.yaml",
                      "image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_THROW(readMapServer(dir + "/short.yaml"), IoError);
}

TEST(OccupancyRasterTest, CastRayStopsAtFirstOccupiedCell) {
  OccupancyRaster raster(100, 10, 0.05, 0.0, 0.0, OccupancyRaster::Cell::kFree);
  for (int row = 0; row < 10; ++row) raster.set(60, row, OccupancyRaster::Cell::kOccupied);
  const double r = raster.castRay(0.525, 0.25, 0.0, 10.0);
  EXPECT_NEAR(r, 3.0 - 0.525, 0.006);
  EXPECT_LT(raster.castRay(0.525, 0.25, M_PI, 10.0), 0.0);  // leaves the raster
}

}  // namespace
}  // namespace slamsim::core
