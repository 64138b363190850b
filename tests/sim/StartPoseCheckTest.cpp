#include <gtest/gtest.h>

#include "TestPaths.h"
#include "sim/StartPoseCheck.h"

namespace slamsim::sim {
namespace {

using core::OccupancyRaster;

// 4 x 4 m of free cells from the origin, with a 0.5 m block occupied at (2..2.5, 2..2.5).
OccupancyRaster planWithBlock() {
  OccupancyRaster plan(80, 80, 0.05, 0.0, 0.0, OccupancyRaster::Cell::kFree);
  for (int row = 40; row < 50; ++row) {
    for (int col = 40; col < 50; ++col) plan.set(col, row, OccupancyRaster::Cell::kOccupied);
  }
  return plan;
}

constexpr RobotFootprint kBox{-0.15, 0.15, -0.16, 0.16};

TEST(StartPoseCheckTest, MecanumFootprintHoldsChassisAndRollers) {
  const RobotFootprint f = RobotDescription::load(test::robotYaml()).footprint;
  EXPECT_NEAR(f.min_x, -0.15, 1e-6);  // the chassis box
  EXPECT_NEAR(f.max_x, 0.15, 1e-6);
  EXPECT_NEAR(f.min_y, -0.159, 1e-3);  // rollers outside the hubs at ly = 0.145
  EXPECT_NEAR(f.max_y, 0.159, 1e-3);
}

TEST(StartPoseCheckTest, FreeStartPasses) {
  EXPECT_EQ(footprintProblem(planWithBlock(), "plan", kBox, {1.0, 1.0, 0.3}), "");
  // Touching the block's face is still clear: no covered cell centre is occupied.
  EXPECT_EQ(footprintProblem(planWithBlock(), "plan", kBox, {1.84, 2.2, 0.0}), "");
}

TEST(StartPoseCheckTest, FootprintOnAnObstacleIsRejected) {
  const std::string problem = footprintProblem(planWithBlock(), "plan", kBox, {1.9, 2.2, 0.0});
  EXPECT_NE(problem.find("inside an obstacle"), std::string::npos) << problem;
  EXPECT_NE(problem.find("plan"), std::string::npos) << problem;
  // Turned by 90 degrees the robot is wider along x and reaches the block from further away.
  EXPECT_EQ(footprintProblem(planWithBlock(), "plan", kBox, {1.87, 2.2, 0.0}), "");
  EXPECT_NE(footprintProblem(planWithBlock(), "plan", kBox, {1.87, 2.2, M_PI / 2}), "");
}

TEST(StartPoseCheckTest, FootprintBeyondThePlanIsOutsideTheWorld) {
  for (const core::Pose2 start : {core::Pose2{-1.0, 1.0, 0.0}, core::Pose2{3.9, 1.0, 0.0},
                                  core::Pose2{1.0, 0.1, 0.0}, core::Pose2{1e9, 1.0, 0.0}}) {
    const std::string problem = footprintProblem(planWithBlock(), "plan", kBox, start);
    EXPECT_NE(problem.find("outside the world"), std::string::npos) << start.x << " " << problem;
  }
}

TEST(StartPoseCheckTest, WithoutAFloorPlanMujocoContactsDecide) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  const std::string world = test::testWorldDir("wall") + "/world.xml";  // wall face at x = 2.64
  EXPECT_EQ(startPoseProblem(world, "", robot, {0.0, 0.0, 0.0}), "");
  const std::string problem = startPoseProblem(world, "", robot, {2.6, 0.0, 0.0});
  EXPECT_NE(problem.find("overlaps geom 'wall'"), std::string::npos) << problem;
}

TEST(StartPoseCheckTest, ShippedFloorPlanAcceptsTheShippedStart) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  const std::string dir = test::sourceDir() + "/worlds/living_room";
  EXPECT_EQ(startPoseProblem(dir + "/world.xml", dir + "/floorplan.yaml", robot, {0.95, 1.2, 0}),
            "");
  EXPECT_NE(startPoseProblem(dir + "/world.xml", dir + "/floorplan.yaml", robot, {2.3, 4.7, 0}),
            "");  // the sofa
}

}  // namespace
}  // namespace slamsim::sim
