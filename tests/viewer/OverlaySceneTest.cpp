#include <gtest/gtest.h>

#include <cmath>

#include "TestPaths.h"
#include "harness/scenario/ScenarioConfig.h"
#include "viewer/OverlayScene.h"

namespace slamsim::viewer {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

bool sameColour(const float a[4], const float b[4]) {
  for (int i = 0; i < 4; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

int countColour(const mjvScene& scene, int first, const float rgba[4], int type) {
  int n = 0;
  for (int i = first; i < scene.ngeom; ++i) {
    if (scene.geoms[i].type == type && sameColour(scene.geoms[i].rgba, rgba)) ++n;
  }
  return n;
}

// mjv_updateScene and the overlays need no OpenGL context: the scene is only filled here.
class OverlaySceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = harness::loadScenario(test::sourceDir() + "/scenarios/living_room_slam.yaml",
                                    {"duration=2", "expect={}"}, kResources);
    harness::RunOptions options;
    options.live_view = true;
    run_ = std::make_unique<harness::LiveRun>(config_, options);
    run_->advance(run_->stepsFor(1.0));
  }
  void TearDown() override { mjv_freeScene(&scene_); }

  int fill(int extra) {
    const sim::Scene& s = run_->liveScene();
    mjv_defaultScene(&scene_);
    mjv_makeScene(s.model(), &scene_, s.model()->ngeom + extra);
    mjvOption option;
    mjv_defaultOption(&option);
    mjvCamera camera;
    mjv_defaultCamera(&camera);
    mjv_updateScene(s.model(), s.data(), &option, nullptr, &camera, mjCAT_ALL, &scene_);
    return scene_.ngeom;
  }

  harness::ScenarioConfig config_;
  std::unique_ptr<harness::LiveRun> run_;
  mjvScene scene_;
};

TEST_F(OverlaySceneTest, EveryReturnOfTheLastScanIsAHitAndTheTrajectoriesAreDrawn) {
  const int model_geoms = fill(20000);
  const PipelineSnapshot snapshot = snapshotPipeline(*run_->pipeline(), run_->time(), false);
  addOverlays(*run_, snapshot, OverlaySet{}, scene_);
  const core::LidarScan& scan = *run_->measurements().scan;
  int returns = 0;
  for (double r : scan.ranges) returns += std::isfinite(r) && r >= scan.range_min ? 1 : 0;
  ASSERT_GT(returns, 300);
  EXPECT_EQ(countColour(scene_, model_geoms, overlay_colour::kLidarHit, mjGEOM_BOX), returns);
  EXPECT_GT(countColour(scene_, model_geoms, overlay_colour::kTruth, mjGEOM_LINE), 3);
  EXPECT_GT(countColour(scene_, model_geoms, overlay_colour::kEstimate, mjGEOM_LINE), 3);
  // Each hit lies where its beam ends: range r from the laser.
  const Eigen::Vector3d laser = run_->measurements().laser_in_world.translation();
  for (int i = model_geoms; i < scene_.ngeom; ++i) {
    if (!sameColour(scene_.geoms[i].rgba, overlay_colour::kLidarHit)) continue;
    const Eigen::Vector3d hit(scene_.geoms[i].pos[0], scene_.geoms[i].pos[1],
                              scene_.geoms[i].pos[2]);
    EXPECT_NEAR(hit.z(), laser.z(), 0.05);
    EXPECT_LT((hit - laser).norm(), scan.range_max);
  }
}

TEST_F(OverlaySceneTest, ToggledOffOverlaysAreLeftOutAndAFullSceneIsNeverOverrun) {
  const int model_geoms = fill(20000);
  OverlaySet none;
  none.lidar2d = none.lidar3d = none.truth = none.estimate = none.map = none.particles =
      none.loop_closures = none.total_station = false;
  addOverlays(*run_, {}, none, scene_);
  EXPECT_EQ(scene_.ngeom, model_geoms);
  mjv_freeScene(&scene_);
  fill(25);
  addOverlays(*run_, {}, OverlaySet{}, scene_);
  EXPECT_EQ(scene_.maxgeom, run_->liveScene().model()->ngeom + 25);
  EXPECT_EQ(scene_.ngeom, scene_.maxgeom);
}

TEST_F(OverlaySceneTest, ParticlesAndLoopClosuresComeFromThePipelineSnapshot) {
  const int model_geoms = fill(20000);
  PipelineSnapshot snapshot;
  for (int i = 0; i < 5; ++i) snapshot.trajectory.push_back({0.1 * i, {1.0 + i, 2.0, 0.0}});
  snapshot.particles = {{1.0, 2.0, 0.0}, {1.1, 2.0, 0.1}, {1.0, 2.1, -0.1}};
  snapshot.loop_closures = {{4, 0, {}}, {7, 1, {}}};  // the second names no pose: left out
  OverlaySet only;
  only.lidar2d = only.lidar3d = only.truth = only.estimate = only.total_station = false;
  addOverlays(*run_, snapshot, only, scene_);
  EXPECT_EQ(countColour(scene_, model_geoms, overlay_colour::kParticle, mjGEOM_ARROW), 3);
  ASSERT_EQ(countColour(scene_, model_geoms, overlay_colour::kLoopClosure, mjGEOM_LINE), 1);
  EXPECT_EQ(scene_.ngeom, model_geoms + 4);
}

// The total station's line of sight, from a run whose station sights the prism.
TEST(SightLineTest, JoinsTheStationAndThePrismWhileTheSightingIsCurrent) {
  const harness::ScenarioConfig config = harness::loadScenario(
      test::sourceDir() + "/scenarios/all_sensors.yaml",
      {"duration=2", "expect={}", "sensors.rgbd.enabled=false", "sensors.lidar3d.enabled=false"},
      kResources);
  harness::RunOptions options;
  options.live_view = true;
  harness::LiveRun run(config, options);
  run.advance(run.stepsFor(1.0));
  ASSERT_TRUE(run.measurements().prism.has_value());
  const sim::Scene& s = run.liveScene();
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(s.model(), &scene, s.model()->ngeom + 20000);
  OverlaySet only;
  only.lidar2d = only.lidar3d = only.truth = only.estimate = only.particles = false;
  addOverlays(run, {}, only, scene);
  ASSERT_EQ(scene.ngeom, 2);  // the line and the station's marker, nothing else
  EXPECT_EQ(scene.geoms[0].type, mjGEOM_LINE);
  EXPECT_TRUE(sameColour(scene.geoms[0].rgba, overlay_colour::kSightLine));
  const Eigen::Vector3d station = run.measurements().station_position;
  EXPECT_NEAR(scene.geoms[1].pos[0], station.x(), 1e-5);
  EXPECT_NEAR(scene.geoms[1].pos[1], station.y(), 1e-5);
  mjv_freeScene(&scene);
}

TEST(MapPanelTest, TheMapFillsThePanelCentredWithThePosesMarked) {
  // 20 x 10 cells of 0.1 m from (0, 0): the left half occupied, the right half free.
  core::OccupancyRaster map(20, 10, 0.1, 0.0, 0.0, core::OccupancyRaster::Cell::kFree);
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) map.set(col, row, core::OccupancyRaster::Cell::kOccupied);
  }
  const int size = 40;  // 2 pixels per cell; the 10 rows fill the middle 20 pixel rows
  const std::vector<unsigned char> rgb = mapPanelPixels(map, {1.5, 0.5, 0.0}, std::nullopt, size);
  const auto pixel = [&](int x, int y) { return &rgb[(static_cast<size_t>(y) * size + x) * 3]; };
  EXPECT_EQ(pixel(5, 20)[0], 0);     // occupied
  EXPECT_EQ(pixel(35, 20)[0], 235);  // free
  EXPECT_EQ(pixel(5, 2)[0], 60);     // outside the map: the panel's background
  // The truth at (1.5 m, 0.5 m): cell (15, 5), pixel (30, 20) drawn green.
  EXPECT_EQ(pixel(30, 20)[1], static_cast<unsigned char>(overlay_colour::kTruth[1] * 255.0f));
  EXPECT_LT(pixel(30, 20)[0], 60);
}

}  // namespace
}  // namespace slamsim::viewer
