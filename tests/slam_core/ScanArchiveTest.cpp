#include <gtest/gtest.h>

#include "SyntheticRoom.h"
#include "slam_core/mapping/ScanArchive.h"

namespace slamsim::core {
namespace {

size_t occupied(const OccupancyRaster& r) {
  size_t n = 0;
  for (int y = 0; y < r.height(); ++y) {
    for (int x = 0; x < r.width(); ++x) n += r.at(x, y) == OccupancyRaster::Cell::kOccupied;
  }
  return n;
}

size_t sameCells(const OccupancyRaster& a, const OccupancyRaster& b) {
  size_t n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) n += a.at(x, y) == b.at(x, y);
  }
  return n;
}

// The archive keeps ranges as float; scans whose ranges are floats already render exactly.
LidarScan floatRanges(LidarScan scan) {
  for (double& r : scan.ranges) r = static_cast<float>(r);
  return scan;
}

// Occupied cells of `truth` with an occupied cell of `map` within one cell (the room's walls lie
// on cell boundaries, where rounding decides the side).
size_t occupiedAgreement(const OccupancyRaster& map, const OccupancyRaster& truth) {
  size_t n = 0;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      if (truth.at(x, y) != OccupancyRaster::Cell::kOccupied) continue;
      const double px = truth.originX() + (x + 0.5) * truth.resolution();
      const double py = truth.originY() + (y + 0.5) * truth.resolution();
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          near = near || map.atPoint(px + dx * truth.resolution(), py + dy * truth.resolution()) ==
                             OccupancyRaster::Cell::kOccupied;
        }
      }
      n += near;
    }
  }
  return n;
}

// Without motion, the archive renders exactly what inserting the scans into a grid gives.
TEST(ScanArchiveTest, RendersLikeTheGridForStaticScans) {
  const std::vector<Pose2> poses = {{1.013, 1.027, 0.0}, {2.0, 1.5, 0.5}, {3.0, 2.5, -1.0}};
  const Pose2 mount{0.1, 0.0, 0.0};
  ScanArchive archive;
  OccupancyGrid grid;
  for (const Pose2& p : poses) {
    const LidarScan scan = floatRanges(test::roomScanAt(p.compose(mount)));
    archive.add(scan, mount);
    grid.insert(scan, p.compose(mount));
  }
  const OccupancyRaster rendered = archive.render(poses);
  const OccupancyRaster direct = grid.toRaster();
  ASSERT_EQ(rendered.width(), direct.width());
  ASSERT_EQ(rendered.height(), direct.height());
  EXPECT_EQ(sameCells(rendered, direct), static_cast<size_t>(direct.width() * direct.height()));
  EXPECT_GT(occupied(direct), 100u);
}

// Re-rendered from other poses, the map moves with them.
TEST(ScanArchiveTest, RenderFollowsTheGivenPoses) {
  ScanArchive archive;
  archive.add(test::roomScanAt({1.0, 1.0, 0.0}), {});
  const OccupancyRaster here = archive.render({{1.0, 1.0, 0.0}});
  const OccupancyRaster shifted = archive.render({{2.0, 1.0, 0.0}});
  EXPECT_NEAR(shifted.originX() - here.originX(), 1.0, 0.051);
  EXPECT_THROW(archive.render({}), std::invalid_argument);
}

// A scan taken while turning at 2 rad/s is bent by 0.2 rad; with the velocity it is rendered
// straight: its walls fall where a static scan's do.
TEST(ScanArchiveTest, DeskewsWithTheBaseVelocity) {
  const Pose2 start{2.013, 2.027, 0.0};
  const double period = 0.1 / 360;  // a 10 Hz scan
  const LidarScan moving = test::timedRoomScan(
      [&](int i) {
        return Pose2{start.x, start.y, 2.0 * i * period};
      },
      0.0, period);
  ScanArchive reference, raw, deskewed;
  reference.add(test::roomScanAt(start), {});
  raw.add(moving, {});
  deskewed.add(moving, {}, Twist2{0.0, 0.0, 2.0});
  const OccupancyRaster truth = reference.render({start});
  const size_t walls = occupiedAgreement(truth, truth);
  const size_t straight = occupiedAgreement(deskewed.render({start}), truth);
  const size_t bent = occupiedAgreement(raw.render({start}), truth);
  EXPECT_GT(walls, 300u);
  EXPECT_GE(straight, static_cast<size_t>(0.95 * walls));
  EXPECT_LT(bent, static_cast<size_t>(0.7 * walls));
}

}  // namespace
}  // namespace slamsim::core
