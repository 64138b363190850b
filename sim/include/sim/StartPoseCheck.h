#pragma once

#include <string>

#include "sim/RobotDescription.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::sim {

// What is wrong with starting `robot` at `start` in a world, or "" when nothing is. A start
// outside the world or inside an obstacle would otherwise show only long after the run began,
// as a robot that cannot follow its route or as unstable physics.
//
// With a floor plan (`floorplan_yaml`, map_server format) the robot's footprint must lie within
// the plan and cover no occupied cell. Without one, MuJoCo tells: placed at the start, the robot
// must not penetrate a world geom other than a plane (the floor) by more than a centimetre;
// such a world has no known extent, so a start beyond its walls passes. Throws the readers'
// errors for a broken floor plan or world.
std::string startPoseProblem(const std::string& world_xml, const std::string& floorplan_yaml,
                             const RobotDescription& robot, const core::Pose2& start);

// The floor-plan test alone. A cell counts as covered when its centre lies inside the
// footprint; unknown cells are allowed. `plan_name` names the plan in the message.
std::string footprintProblem(const core::OccupancyRaster& plan, const std::string& plan_name,
                             const RobotFootprint& footprint, const core::Pose2& start);

}  // namespace slamsim::sim
