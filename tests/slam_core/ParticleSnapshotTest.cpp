// particles_*.png: a decodable RGB image of the map with the particles in red and the best one
// in blue, the same bytes for the same input.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "slam_core/io/PngImage.h"
#include "slam_core/rbpf/ParticleSnapshot.h"

namespace slamsim::core {
namespace {

// The 6 x 4 m room at 5 cm: walls occupied, inside free.
OccupancyRaster roomRaster() {
  OccupancyRaster raster(120, 80, 0.05, 0.0, 0.0, OccupancyRaster::Cell::kFree);
  for (int c = 0; c < 120; ++c) {
    raster.set(c, 0, OccupancyRaster::Cell::kOccupied);
    raster.set(c, 79, OccupancyRaster::Cell::kOccupied);
  }
  for (int r = 0; r < 80; ++r) {
    raster.set(0, r, OccupancyRaster::Cell::kOccupied);
    raster.set(119, r, OccupancyRaster::Cell::kOccupied);
  }
  return raster;
}

// Particles a few centimetres apart around (4, 2), away from the inset in the top-left corner.
std::vector<Pose2> cloud() {
  return {{4.0, 2.0, 0.0}, {4.03, 2.01, 0.1}, {3.98, 1.97, -0.1}, {4.01, 2.04, 0.05}};
}

struct PixelCounts {
  size_t red = 0, blue = 0, black = 0, white = 0, grey = 0;
};

// Colours well inside the particle's (220, 30, 30) and the best one's (30, 60, 230), so
// anti-aliased edges do not count.
PixelCounts countPixels(const DecodedPng& png) {
  PixelCounts n;
  for (size_t i = 0; i + 2 < png.samples.size(); i += 3) {
    const int r = png.samples[i], g = png.samples[i + 1], b = png.samples[i + 2];
    if (r > 180 && g < 70 && b < 70) ++n.red;
    if (b > 190 && r < 70 && g < 100) ++n.blue;
    if (r == 0 && g == 0 && b == 0) ++n.black;
    if (r == 255 && g == 255 && b == 255) ++n.white;
    if (r == 205 && g == 205 && b == 205) ++n.grey;
  }
  return n;
}

TEST(ParticleSnapshotTest, DecodesAsAnRgbImageOfTheExpectedSize) {
  const DecodedPng png = decodePng(encodeParticleSnapshotPng(roomRaster(), cloud(), 1, "test"));
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.bit_depth, 8);
  // 6 x 4 m drawn with the longest side 800 px: 800 x 534, plus the 24 px title line.
  EXPECT_NEAR(png.width, 800, 1);
  EXPECT_NEAR(png.height, 534 + 24, 1);
  EXPECT_EQ(png.samples.size(), static_cast<size_t>(png.width) * png.height * 3);
}

// Even a tiny or empty map leaves room for the 400 px inset and the title.
TEST(ParticleSnapshotTest, HasTheMinimumSizeForATinyMap) {
  for (const OccupancyRaster& map : {OccupancyRaster(), OccupancyRaster(4, 2, 0.05, 0, 0)}) {
    const DecodedPng png = decodePng(encodeParticleSnapshotPng(map, {{0, 0, 0}}, 0, "tiny"));
    EXPECT_GE(png.width, 400);
    EXPECT_GE(png.height, 400 + 24);
  }
}

TEST(ParticleSnapshotTest, ShowsParticlesInRedTheBestInBlueAndTheMap) {
  const DecodedPng png = decodePng(encodeParticleSnapshotPng(roomRaster(), cloud(), 2, "test"));
  const PixelCounts n = countPixels(png);
  EXPECT_GT(n.red, 10u);
  EXPECT_GT(n.blue, 5u);
  EXPECT_GT(n.black, 1000u);   // walls
  EXPECT_GT(n.white, 10000u);  // free space (and the title line)
  // The particles are drawn where they are: the blue dot of the best particle (3.98, 1.97) is
  // at x = 3.98 m * 133.3 px/m = 531 px, y = 24 + (4 - 1.97) * 133.3 = 295 px in the whole map.
  bool blue_near_best = false;
  for (int v = 290; v <= 300; ++v) {
    for (int u = 526; u <= 536; ++u) {
      const size_t i = (static_cast<size_t>(v) * png.width + u) * 3;
      blue_near_best = blue_near_best || (png.samples[i + 2] > 190 && png.samples[i] < 70);
    }
  }
  EXPECT_TRUE(blue_near_best);
}

// The best particle is drawn last: on top of others at the same place it shows as much blue as
// when drawn alone (drawn first, the red dots would cover all but its rim: a quarter).
TEST(ParticleSnapshotTest, BestParticleIsDrawnOnTop) {
  const std::vector<Pose2> same(5, Pose2{4.0, 2.0, 0.3});
  const size_t alone =
      countPixels(decodePng(encodeParticleSnapshotPng(roomRaster(), {same[0]}, 0, "alone"))).blue;
  ASSERT_GT(alone, 20u);
  for (size_t best : {size_t{0}, size_t{4}}) {
    const PixelCounts n =
        countPixels(decodePng(encodeParticleSnapshotPng(roomRaster(), same, best, "stack")));
    EXPECT_GE(static_cast<double>(n.blue), 0.9 * alone) << best;
  }
}

TEST(ParticleSnapshotTest, NoParticlesNoRedOrBlue) {
  const PixelCounts n =
      countPixels(decodePng(encodeParticleSnapshotPng(roomRaster(), {}, 0, "empty")));
  EXPECT_EQ(n.red, 0u);
  EXPECT_EQ(n.blue, 0u);
  EXPECT_GT(n.black, 1000u);
}

TEST(ParticleSnapshotTest, SameInputSameBytes) {
  const std::string a = encodeParticleSnapshotPng(roomRaster(), cloud(), 1, "caption");
  const std::string b = encodeParticleSnapshotPng(roomRaster(), cloud(), 1, "caption");
  EXPECT_EQ(a, b);
  std::vector<Pose2> moved = cloud();
  moved[0].x += 0.2;
  EXPECT_NE(a, encodeParticleSnapshotPng(roomRaster(), moved, 1, "caption"));
  EXPECT_NE(a, encodeParticleSnapshotPng(roomRaster(), cloud(), 1, "other caption"));
}

}  // namespace
}  // namespace slamsim::core
