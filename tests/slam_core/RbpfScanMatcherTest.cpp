// GMapping's scan matcher: how a scan is prepared, what insertion marks, and in the synthetic
// room that the score and likelihood peak at the pose a map was built from and that hill
// climbing finds that pose again.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "SyntheticRoom.h"
#include "slam_core/rbpf/RbpfScanMatcher.h"

namespace slamsim::core {
namespace {

constexpr double kResolution = 0.05;
// The room's walls lie on multiples of 5 cm, exactly on cell borders, where rounding splits a
// wall's hits between two rows of cells. The map frame is the room's moved by a fraction of a
// cell, so that the walls lie inside cells as real walls do; poses below are in the map frame
// and scans are cast from the corresponding room pose.
const Pose2 kMapFrame{0.013, 0.027, 0.0};
const Pose2 kTruth{2.013, 2.527, 0.3};

RbpfScan prepareRoomScan(const Pose2& map_pose) {
  return RbpfScan::prepare(test::roomScanAt(kMapFrame.inverse().compose(map_pose)), Pose2{}, 30.0,
                           30.0, kResolution, std::nullopt);
}

SharedTileMap roomMapFrom(const Pose2& map_pose) {
  SharedTileMap map(kResolution);
  RbpfScanMatcher::insert(map, map_pose, prepareRoomScan(map_pose));
  return map;
}

Pose2 offsetBy(const Pose2& pose, const Pose2& d) {
  return {pose.x + d.x, pose.y + d.y, normalizeAngle(pose.yaw + d.yaw)};
}

void expectNear(const Eigen::Vector2d& actual, double x, double y, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x(), x, tolerance);
  EXPECT_NEAR(actual.y(), y, tolerance);
}

// Beam by beam: what is dropped, what is cut, where the hit and the point in front of it lie.
TEST(RbpfScanMatcherTest, PrepareSortsBeams) {
  LidarScan scan;
  scan.angle_min = 0.1;
  scan.angle_increment = 0.5;
  scan.ranges = {1.0,                                       // hit
                 LidarScan::kNoReturn,                      // no return: dropped
                 std::numeric_limits<double>::quiet_NaN(),  // dropped
                 5.0,                                       // at max_range: a no return
                 6.0,                                       // beyond max_range
                 4.5,                                       // beyond the usable range: cut
                 4.0,                                       // at the usable range: a hit
                 0.03};                                     // shorter than a cell
  const RbpfScan s =
      RbpfScan::prepare(scan, Pose2{0.1, 0.0, 0.2}, 4.0, 5.0, kResolution, std::nullopt);
  EXPECT_DOUBLE_EQ(s.laser_in_base.x, 0.1);
  EXPECT_DOUBLE_EQ(s.laser_in_base.yaw, 0.2);
  const auto angle = [&](int i) { return scan.angle_min + i * scan.angle_increment; };
  ASSERT_EQ(s.hits.size(), 3u);
  ASSERT_EQ(s.in_front.size(), 3u);
  ASSERT_EQ(s.cut.size(), 1u);
  expectNear(s.hits[0], std::cos(angle(0)), std::sin(angle(0)));
  expectNear(s.hits[1], 4.0 * std::cos(angle(6)), 4.0 * std::sin(angle(6)));
  expectNear(s.hits[2], 0.03 * std::cos(angle(7)), 0.03 * std::sin(angle(7)));
  // sqrt(2) resolutions closer along the beam; at the laser for a beam shorter than that.
  const double back = std::sqrt(2.0) * kResolution;
  expectNear(s.in_front[0], (1.0 - back) * std::cos(angle(0)), (1.0 - back) * std::sin(angle(0)));
  expectNear(s.in_front[1], (4.0 - back) * std::cos(angle(6)), (4.0 - back) * std::sin(angle(6)));
  expectNear(s.in_front[2], 0.0, 0.0);
  // A cut beam ends at the usable range.
  expectNear(s.cut[0], 4.0 * std::cos(angle(5)), 4.0 * std::sin(angle(5)));
}

TEST(RbpfScanMatcherTest, PrepareDropsBeamsBelowRangeMin) {
  LidarScan scan;
  scan.angle_increment = 0.1;
  scan.range_min = 0.1;
  scan.ranges = {0.05, 0.1, 2.0};
  const RbpfScan s = RbpfScan::prepare(scan, Pose2{}, 10.0, 10.0, kResolution, std::nullopt);
  ASSERT_EQ(s.hits.size(), 2u);
  expectNear(s.hits[0], 0.1 * std::cos(0.1), 0.1 * std::sin(0.1));
}

// Driving forward at 1 m/s, a beam fired 0.1 s after beam 0 is measured from 10 cm further on:
// seen from beam 0's pose its end lies 10 cm further forward. Without a velocity, or for beam
// 0, nothing moves.
TEST(RbpfScanMatcherTest, PrepareDeskewsWithTheBaseVelocity) {
  LidarScan scan;
  scan.angle_increment = M_PI / 2;
  scan.ranges = {1.0, 1.0};
  scan.beam_time = {0.0, 0.1};
  const RbpfScan moving =
      RbpfScan::prepare(scan, Pose2{}, 10.0, 10.0, kResolution, Twist2{1.0, 0.0, 0.0});
  ASSERT_EQ(moving.hits.size(), 2u);
  expectNear(moving.hits[0], 1.0, 0.0);
  expectNear(moving.hits[1], 0.1, 1.0);
  const RbpfScan still = RbpfScan::prepare(scan, Pose2{}, 10.0, 10.0, kResolution, std::nullopt);
  expectNear(still.hits[1], 0.0, 1.0);
}

// No surface anywhere: every beam costs -0.5 / lsigma, and none scores.
TEST(RbpfScanMatcherTest, EmptyMapGivesTheNoHitLikelihood) {
  const RbpfScan scan = prepareRoomScan(kTruth);
  const RbpfMatcherSettings settings;
  const RbpfScanMatcher matcher(settings);
  const SharedTileMap empty(kResolution);
  EXPECT_EQ(matcher.score(empty, kTruth, scan), 0.0);
  EXPECT_NEAR(matcher.logLikelihood(empty, kTruth, scan),
              -0.5 / settings.lsigma * static_cast<double>(scan.hits.size()), 1e-9);
}

// Inserting draws the room: the end points' cells are surfaces, the laser's cell and the
// space between are free, outside the walls nothing is known.
TEST(RbpfScanMatcherTest, InsertMarksWallsAndFreeSpace) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  const OccupancyRaster raster = map.toRaster(0.25);
  size_t occupied_ends = 0, free_midpoints = 0;
  for (const Eigen::Vector2d& p : scan.hits) {
    const Pose2 end = kTruth.compose({p.x(), p.y(), 0.0});
    const Pose2 mid = kTruth.compose({0.5 * p.x(), 0.5 * p.y(), 0.0});
    occupied_ends += raster.atPoint(end.x, end.y) == OccupancyRaster::Cell::kOccupied;
    free_midpoints += raster.atPoint(mid.x, mid.y) == OccupancyRaster::Cell::kFree;
  }
  // A few end cells are crossed by beams to neighbouring cells often enough to fall to
  // occ_thresh or below.
  EXPECT_GT(occupied_ends, 0.95 * scan.hits.size());
  EXPECT_EQ(free_midpoints, scan.hits.size());
  EXPECT_EQ(raster.atPoint(kTruth.x, kTruth.y), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(raster.atPoint(7.0, 2.0), OccupancyRaster::Cell::kUnknown);  // outside the room
}

// Cut beams (no return before the usable range) clear space but mark no surface.
TEST(RbpfScanMatcherTest, InsertedCutBeamsAddNoHits) {
  const RbpfScan scan = RbpfScan::prepare(test::roomScanAt({2.0, 2.5, 0.3}), Pose2{}, 0.5, 30.0,
                                          kResolution, std::nullopt);
  ASSERT_TRUE(scan.hits.empty());  // every wall is further than 0.5 m
  ASSERT_EQ(scan.cut.size(), 360u);
  SharedTileMap map(kResolution);
  RbpfScanMatcher::insert(map, kTruth, scan);
  size_t visited = 0, hit = 0;
  map.forEachTile([&](const SharedTileMap::Tile* tile) {
    for (const HitCell& c : *tile) {
      visited += c.visits > 0;
      hit += c.hits;
    }
  });
  EXPECT_GT(visited, 200u);  // a disc of 0.5 m: ~300 cells of 5 cm
  EXPECT_EQ(hit, 0u);
}

// The map holds the scan's own end points: at the true pose nearly every beam meets its
// surface at distance ~0 (a few share a cell with another beam, face a wall at a grazing angle,
// where the cell in front of the end is wall too, or meet the bug described below), so the
// score is close to the beam count.
TEST(RbpfScanMatcherTest, ScoreAtTheTruePoseIsNearlyTheBeamCount) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  const double beams = static_cast<double>(scan.hits.size());
  EXPECT_EQ(beams, 360.0);
  EXPECT_LE(matcher.score(map, kTruth, scan), beams);
  EXPECT_GT(matcher.score(map, kTruth, scan), 0.95 * beams);
}

// With GMapping's defaults the score is flat at the centimetre scale (sigma = 0.05 m^2: a beam
// 3 cm off still scores 0.98) and beams at grazing angles switch between found and not found,
// so only offsets of several centimetres are sure to score lower; these do, clearly.
TEST(RbpfScanMatcherTest, ScoreAndLikelihoodPeakAtTheTruePose) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  const double score = matcher.score(map, kTruth, scan);
  const double likelihood = matcher.logLikelihood(map, kTruth, scan);
  const Pose2 offsets[] = {{0.1, 0, 0}, {-0.1, 0, 0}, {0, 0.1, 0},       {0, -0.1, 0},
                           {0, 0, 0.1}, {0, 0, -0.1}, {0.05, 0.05, 0.03}};
  for (const Pose2& d : offsets) {
    const Pose2 off = offsetBy(kTruth, d);
    EXPECT_LT(matcher.score(map, off, scan), 0.8 * score) << d.x << " " << d.y << " " << d.yaw;
    EXPECT_LT(matcher.logLikelihood(map, off, scan), likelihood - 100.0)
        << d.x << " " << d.y << " " << d.yaw;
  }
}

// Hill climbing from 5 to 13 cm off ends within a few centimetres of the pose the map was
// built from, at a higher score than it started; from the true pose it stays near. (The
// staircase of beams switching between found and not found leaves local maxima a few
// centimetres out, so the bound is loose; OptimizeRecoversTheTruePoseWithinACentimetre below
// holds the tighter one for small offsets.)
TEST(RbpfScanMatcherTest, OptimizeClimbsToTheTruePose) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  const Pose2 starts[] = {{0.04, -0.03, 0.03},
                          {-0.03, 0.04, -0.03},
                          {0.08, 0.05, 0.05},
                          {-0.1, 0.08, 0.08},
                          {0.0, 0.0, 0.0}};
  for (const Pose2& d : starts) {
    const Pose2 start = offsetBy(kTruth, d);
    double best_score = -1.0;
    const Pose2 found = matcher.optimize(map, start, scan, &best_score);
    EXPECT_LT(found.distanceTo(kTruth), 0.04) << d.x << " " << d.y << " " << d.yaw;
    EXPECT_LT(std::abs(normalizeAngle(found.yaw - kTruth.yaw)), 0.03)
        << d.x << " " << d.y << " " << d.yaw;
    EXPECT_DOUBLE_EQ(best_score, matcher.score(map, found, scan));
    if (d.yaw != 0.0) {
      EXPECT_GT(best_score, matcher.score(map, start, scan) + 10.0);
    }
  }
}

// From a few centimetres off, and from the true pose itself, the climb ends within a
// centimetre: every beam finds the surface it mapped (BeamWhoseFrontPointIsNearStillMatches).
TEST(RbpfScanMatcherTest, OptimizeRecoversTheTruePoseWithinACentimetre) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  for (const Pose2& d : {Pose2{0.04, -0.03, 0.03}, Pose2{-0.03, 0.04, -0.03}, Pose2{}}) {
    const Pose2 found = matcher.optimize(map, offsetBy(kTruth, d), scan, nullptr);
    EXPECT_LT(found.distanceTo(kTruth), 0.01) << d.x << " " << d.y << " " << d.yaw;
    EXPECT_LT(std::abs(normalizeAngle(found.yaw - kTruth.yaw)), 0.01);
  }
}

// A scan from a second pose matched against the map of the first: from starts 10 to 13 cm
// off, as a poor odometry would give, the climb ends within a few centimetres.
TEST(RbpfScanMatcherTest, OptimizeRegistersAScanFromAnotherPose) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const Pose2 second{2.313, 2.427, 0.45};
  const RbpfScan scan = prepareRoomScan(second);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  for (const Pose2& d : {Pose2{-0.1, 0.08, 0.08}, Pose2{0.08, 0.05, -0.05}}) {
    const Pose2 found = matcher.optimize(map, offsetBy(second, d), scan, nullptr);
    EXPECT_LT(found.distanceTo(second), 0.03) << d.x << " " << d.y << " " << d.yaw;
    EXPECT_LT(std::abs(normalizeAngle(found.yaw - second.yaw)), 0.03);
  }
}

// A map of one beam from (0.01, 0.01), inserted and matched at that pose.
struct OneBeam {
  SharedTileMap map{kResolution};
  RbpfScan scan;
  Pose2 pose{0.01, 0.01, 0.0};
};

OneBeam oneBeam(double angle, double range) {
  OneBeam b;
  LidarScan scan;
  scan.angle_min = angle;
  scan.ranges = {range};
  b.scan = RbpfScan::prepare(scan, Pose2{}, 10.0, 10.0, kResolution, std::nullopt);
  RbpfScanMatcher::insert(b.map, b.pose, b.scan);
  return b;
}

// Along x to (0.745, 0.01) in cell (14, 0); the point in front, sqrt(2) cells back at 0.674, is
// in free cell (13, 0).
// The end cell is the only surface, so the scan matches itself at distance 0: score exp(0) = 1,
// likelihood -0 / lsigma = 0.
TEST(RbpfScanMatcherTest, BeamMatchesItsOwnSurface) {
  const OneBeam b = oneBeam(0.0, 0.735);
  ASSERT_EQ(b.map.cellOf(b.pose.x + b.scan.hits.at(0).x()), 14);
  ASSERT_EQ(b.map.cellOf(b.pose.x + b.scan.in_front.at(0).x()), 13);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  EXPECT_NEAR(matcher.score(b.map, b.pose, b.scan), 1.0, 1e-9);
  EXPECT_NEAR(matcher.logLikelihood(b.map, b.pose, b.scan), 0.0, 1e-9);
}

// A slanted beam ending deep in its cell: the point in front of it (sqrt(2) cells back) is in
// another cell, so the surface the beam mapped is not rejected as its own "front" cell and the
// beam matches itself exactly.
TEST(RbpfScanMatcherTest, BeamWhoseFrontPointIsNearStillMatches) {
  const OneBeam b = oneBeam(M_PI / 4, 0.735 * std::sqrt(2.0));
  const Eigen::Vector2d& hit = b.scan.hits.at(0);
  const Eigen::Vector2d& front = b.scan.in_front.at(0);
  ASSERT_EQ(b.map.cellOf(b.pose.x + hit.x()), 14);
  ASSERT_EQ(b.map.cellOf(b.pose.y + hit.y()), 14);
  EXPECT_NE(b.map.cellOf(b.pose.x + front.x()) * 1000 + b.map.cellOf(b.pose.y + front.y()),
            14 * 1000 + 14);
  const RbpfScanMatcher matcher{RbpfMatcherSettings{}};
  EXPECT_NEAR(matcher.score(b.map, b.pose, b.scan), 1.0, 1e-9);
  EXPECT_NEAR(matcher.logLikelihood(b.map, b.pose, b.scan), 0.0, 1e-9);
}

// lskip = 1 uses beams 0, 2, 4, ...: the same figures as a scan of those beams only.
TEST(RbpfScanMatcherTest, LskipUsesEveryOtherBeam) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  RbpfScan even = scan;
  even.hits.clear();
  even.in_front.clear();
  for (size_t i = 0; i < scan.hits.size(); i += 2) {
    even.hits.push_back(scan.hits[i]);
    even.in_front.push_back(scan.in_front[i]);
  }
  RbpfMatcherSettings skipping;
  skipping.lskip = 1;
  const RbpfScanMatcher all{RbpfMatcherSettings{}}, every_other{skipping};
  const Pose2 off = offsetBy(kTruth, {0.02, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(every_other.score(map, off, scan), all.score(map, off, even));
  EXPECT_DOUBLE_EQ(every_other.logLikelihood(map, off, scan), all.logLikelihood(map, off, even));
  EXPECT_LT(every_other.score(map, off, scan), all.score(map, off, scan));
}

// A surface more than kernel_size cells from a beam's end is not seen: with kernel 0 the
// beams of a scan 12 cm off find (almost) nothing; kernel 3 reaches them.
TEST(RbpfScanMatcherTest, KernelSizeLimitsTheSearch) {
  const SharedTileMap map = roomMapFrom(kTruth);
  const RbpfScan scan = prepareRoomScan(kTruth);
  RbpfMatcherSettings narrow, wide;
  narrow.kernel_size = 0;
  wide.kernel_size = 3;
  const Pose2 off = offsetBy(kTruth, {0.12, 0.12, 0.0});
  const double beams = static_cast<double>(scan.hits.size());
  const double no_hit = -0.5 / narrow.lsigma;
  // Kernel 0: most beams fall back to the no-hit likelihood.
  EXPECT_LT(RbpfScanMatcher(narrow).logLikelihood(map, off, scan), 0.8 * beams * no_hit);
  EXPECT_GT(RbpfScanMatcher(wide).logLikelihood(map, off, scan),
            RbpfScanMatcher(narrow).logLikelihood(map, off, scan));
}

}  // namespace
}  // namespace slamsim::core
