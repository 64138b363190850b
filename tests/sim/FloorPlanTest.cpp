// The generated ground-truth floor plans agree with the MJCF they come from: rays cast by
// MuJoCo from random free cells at the slice height hit the raster's occupied cells at the
// same range within one cell.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "SplitMix64.h"
#include "TestPaths.h"
#include "sim/FloorPlanRasterizer.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::sim {
namespace {

using test::SplitMix64;

// Fraction of rays from free cells that meet the plan's first occupied cell within one cell of
// MuJoCo's first hit, for the plan `stem` sliced at `height`.
double agreement(const std::string& world, int rays, const std::string& stem = "floorplan",
                 double height = FloorPlanSettings().height) {
  const MujocoModel model = MujocoModel::fromFile(test::worldXml(world));
  const core::OccupancyRaster raster =
      core::readMapServer(test::sourceDir() + "/worlds/" + world + "/" + stem + ".yaml");
  FloorPlanSettings settings;
  settings.height = height;
  SplitMix64 rng{42};
  int agreed = 0;
  int cast = 0;
  while (cast < rays) {
    const int col = static_cast<int>(rng.uniform() * raster.width());
    const int row = static_cast<int>(rng.uniform() * raster.height());
    if (raster.at(col, row) != core::OccupancyRaster::Cell::kFree) continue;
    const double x = raster.cellCenterX(col), y = raster.cellCenterY(row);
    const double angle = rng.uniform() * 2.0 * M_PI;
    const mjtNum origin[3] = {x, y, settings.height};
    const mjtNum dir[3] = {std::cos(angle), std::sin(angle), 0.0};
    int geom = -1;
    const double mujoco_range =
        mj_ray(model.model(), model.data(), origin, dir, nullptr, 1, -1, &geom);
    // Rays may cross the whole plan (the flyover is 220 m long).
    const double raster_range = raster.castRay(
        x, y, angle, std::hypot(raster.width(), raster.height()) * raster.resolution());
    ++cast;
    if (mujoco_range < 0.0) {
      agreed += raster_range < 0.0;  // both see nothing (outside the building)
    } else if (raster_range >= 0.0 &&
               std::abs(mujoco_range - raster_range) <= raster.resolution()) {
      ++agreed;
    } else if (std::getenv("FLOORPLAN_DEBUG")) {
      std::printf("miss from (%.3f, %.3f) angle %.3f: mujoco %.3f (geom %s) raster %.3f\n", x, y,
                  angle, mujoco_range, mj_id2name(model.model(), mjOBJ_GEOM, geom), raster_range);
    }
  }
  const double fraction = static_cast<double>(agreed) / cast;
  std::printf("%s: %d of %d rays agree (%.2f %%)\n", world.c_str(), agreed, cast, 100.0 * fraction);
  return fraction;
}

TEST(FloorPlanTest, LivingRoomPlanAgreesWithRayCasts) {
  EXPECT_GE(agreement("living_room", 5000), 0.99);
}

TEST(FloorPlanTest, OfficeCorridorPlanAgreesWithRayCasts) {
  EXPECT_GE(agreement("office_corridor", 5000), 0.99);
}

// 1.2 km of corridors: rays run down 180 m wings, past door recesses and junctions.
TEST(FloorPlanTest, LargeLoopPlanAgreesWithRayCasts) {
  EXPECT_GE(agreement("large_loop", 5000), 0.99);
}

// The large worlds list their levels (floor plan and slice height) in levels.yaml.
TEST(FloorPlanTest, EveryLevelOfTheLargeWorldsAgreesWithRayCasts) {
  int levels = 0;
  for (const char* world : {"building_parking", "underground_parking", "flyover"}) {
    const YAML::Node list =
        YAML::LoadFile(test::sourceDir() + "/worlds/" + world + "/levels.yaml")["levels"];
    for (const YAML::Node& level : list) {
      const std::string stem = level["floorplan"].as<std::string>();
      EXPECT_GE(agreement(world, 5000, stem, level["height"].as<double>()), 0.99)
          << world << " " << stem;
      ++levels;
    }
  }
  EXPECT_EQ(levels, 4);
}

TEST(FloorPlanTest, RasterizesABoxExactly) {
  const MujocoModel model = MujocoModel::fromXmlString(
      "<mujoco><worldbody><geom type=\"plane\" size=\"5 5 .1\"/>"
      "<geom type=\"box\" pos=\"1 1 0.5\" size=\"0.5 0.25 0.5\"/></worldbody></mujoco>");
  FloorPlanSettings settings;
  settings.margin = 0.0;
  const core::OccupancyRaster raster = FloorPlanRasterizer(settings).rasterize(model);
  int occupied = 0;
  for (int r = 0; r < raster.height(); ++r)
    for (int c = 0; c < raster.width(); ++c)
      occupied += raster.at(c, r) == core::OccupancyRaster::Cell::kOccupied;
  EXPECT_EQ(occupied, 20 * 10);  // 1.0 x 0.5 m at 5 cm
  EXPECT_EQ(raster.atPoint(1.0, 1.0), core::OccupancyRaster::Cell::kOccupied);
}

TEST(FloorPlanTest, GeomsAboveTheSliceAreIgnored) {
  const MujocoModel model = MujocoModel::fromXmlString(
      "<mujoco><worldbody><geom type=\"box\" pos=\"0 0 0.1\" size=\"1 1 0.05\"/>"
      "<geom type=\"box\" pos=\"0 0 2.0\" size=\"1 1 0.05\"/>"
      "<geom type=\"cylinder\" pos=\"3 0 1\" size=\"0.2 1\"/></worldbody></mujoco>");
  const core::OccupancyRaster raster = FloorPlanRasterizer({}).rasterize(model);
  // Only the cylinder crosses the slice, so the raster spans it and its margin alone.
  EXPECT_EQ(raster.width(), 18);  // 0.4 m + two 0.25 m margins
  EXPECT_EQ(raster.atPoint(0.0, 0.0), core::OccupancyRaster::Cell::kUnknown);
  EXPECT_EQ(raster.atPoint(3.0, 0.0), core::OccupancyRaster::Cell::kOccupied);
}

}  // namespace
}  // namespace slamsim::sim
