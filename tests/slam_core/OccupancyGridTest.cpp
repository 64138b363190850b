#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/eval/TrajectoryMetrics.h"
#include "slam_core/mapping/OccupancyGrid.h"

namespace slamsim::core {
namespace {

// A full-circle scan from (0, 0) of a wall at x = 2 (beams that miss return nothing).
LidarScan wallScan() {
  LidarScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 720;
  for (int i = 0; i < 720; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    const double c = std::cos(a);
    scan.ranges.push_back(c > 0.3 ? 2.0 / c : LidarScan::kNoReturn);
  }
  return scan;
}

TEST(OccupancyGridTest, WallIsOccupiedAndTheSpaceBeforeItFree) {
  OccupancyGrid grid;
  for (int k = 0; k < 3; ++k) grid.insert(wallScan(), {0.0, 0.0, 0.0});
  const OccupancyRaster r = grid.toRaster();
  EXPECT_EQ(r.atPoint(2.01, 0.0), OccupancyRaster::Cell::kOccupied);
  EXPECT_EQ(r.atPoint(2.01, 1.5), OccupancyRaster::Cell::kOccupied);
  EXPECT_EQ(r.atPoint(1.0, 0.0), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(r.atPoint(-2.0, 0.0), OccupancyRaster::Cell::kUnknown);  // no return: no evidence
  EXPECT_EQ(r.atPoint(3.0, 0.0), OccupancyRaster::Cell::kUnknown);   // behind the wall
}

// Beams without a return clear free space only when asked to (max_clear_range > 0).
TEST(OccupancyGridTest, NoReturnBeamsClearOnlyWhenConfigured) {
  OccupancyGrid::Settings settings;
  settings.max_clear_range = 6.0;
  OccupancyGrid grid(settings);
  for (int k = 0; k < 3; ++k) grid.insert(wallScan(), {0.0, 0.0, 0.0});
  EXPECT_EQ(grid.toRaster().atPoint(-2.0, 0.0), OccupancyRaster::Cell::kFree);
}

// A dropout (a beam that missed a wall other scans see) must not erase the wall: by default a
// no-return beam is no evidence of free space.
TEST(OccupancyGridTest, DropoutsDoNotEraseWalls) {
  OccupancyGrid grid;
  LidarScan dropouts = wallScan();
  for (double& r : dropouts.ranges) r = LidarScan::kNoReturn;
  grid.insert(wallScan(), {0.0, 0.0, 0.0});
  for (int k = 0; k < 20; ++k) grid.insert(dropouts, {0.0, 0.0, 0.0});
  EXPECT_EQ(grid.toRaster().atPoint(2.01, 0.0), OccupancyRaster::Cell::kOccupied);
}

TEST(OccupancyGridTest, MapAgreementOfAPerfectMapIsOne) {
  OccupancyRaster truth(40, 40, 0.05, 0.0, 0.0, OccupancyRaster::Cell::kFree);
  for (int r = 0; r < 40; ++r) truth.set(20, r, OccupancyRaster::Cell::kOccupied);
  const MapAgreement same = compareMaps(truth, truth);
  EXPECT_DOUBLE_EQ(same.precision, 1.0);
  EXPECT_DOUBLE_EQ(same.recall, 1.0);
  EXPECT_DOUBLE_EQ(same.iou, 1.0);
  // A map one cell off still agrees within the one-cell tolerance; three cells off does not.
  OccupancyRaster shifted(40, 40, 0.05, 0.05, 0.0, OccupancyRaster::Cell::kFree);
  for (int r = 0; r < 40; ++r) shifted.set(20, r, OccupancyRaster::Cell::kOccupied);
  EXPECT_GT(compareMaps(shifted, truth).precision, 0.9);
  OccupancyRaster far(40, 40, 0.05, 0.15, 0.0, OccupancyRaster::Cell::kFree);
  for (int r = 0; r < 40; ++r) far.set(20, r, OccupancyRaster::Cell::kOccupied);
  EXPECT_LT(compareMaps(far, truth).precision, 0.1);
}

TEST(TrajectoryMetricsTest, AteWithAndWithoutAlignment) {
  std::vector<PosePair> pairs;
  const Pose2 offset{0.1, -0.2, 0.05};  // a rigid error of the whole estimate
  for (int i = 0; i < 100; ++i) {
    const Pose2 truth{0.1 * i, std::sin(0.1 * i), 0.02 * i};
    pairs.push_back({0.1 * i, offset.compose(truth), truth});
  }
  const TrajectoryErrors e = evaluateTrajectory(pairs);
  EXPECT_GT(e.ate_rmse, 0.1);
  EXPECT_NEAR(e.ate_rmse_aligned, 0.0, 1e-9);
  EXPECT_NEAR(e.rpe_per_s, 0.0, 1e-9);  // relative motion is untouched by a rigid offset
  EXPECT_NEAR(e.rpe_per_m, 0.0, 1e-9);
  std::vector<PosePair> exact;
  for (const PosePair& p : pairs) exact.push_back({p.time, p.truth, p.truth});
  EXPECT_NEAR(evaluateTrajectory(exact).ate_rmse, 0.0, 1e-12);
}

TEST(TrajectoryMetricsTest, ConstantTranslationErrorIsTheAte) {
  std::vector<PosePair> pairs;
  for (int i = 0; i < 10; ++i)
    pairs.push_back({double(i), {i + 0.03, 0.04, 0.0}, {double(i), 0.0, 0.0}});
  EXPECT_NEAR(evaluateTrajectory(pairs).ate_rmse, 0.05, 1e-12);
}

TEST(TrajectoryMetricsTest, ErrorSplitsAlongTheAxesAndHeading) {
  std::vector<PosePair> pairs;
  // 3 cm along x, 4 cm along y, and a heading off by 0.1 rad, wrapped across +-pi.
  for (int i = 0; i < 10; ++i) {
    pairs.push_back({double(i), {i + 0.03, 0.04, M_PI - 0.05}, {double(i), 0.0, -M_PI + 0.05}});
  }
  const TrajectoryErrors e = evaluateTrajectory(pairs);
  EXPECT_NEAR(e.ate_x_rmse, 0.03, 1e-12);
  EXPECT_NEAR(e.ate_y_rmse, 0.04, 1e-12);
  EXPECT_NEAR(e.yaw_rmse, 0.1, 1e-9);
}

}  // namespace
}  // namespace slamsim::core
