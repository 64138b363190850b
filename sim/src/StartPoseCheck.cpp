#include "sim/StartPoseCheck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/ResourceLocator.h"
#include "sim/Scene.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::sim {
namespace {

// Penetration MuJoCo may report for a robot that merely touches a wall at the start.
constexpr double kContactTolerance = 0.01;  // m

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", v);
  return text;
}

std::string poseText(const core::Pose2& start) {
  return "(" + metres(start.x) + ", " + metres(start.y) + ", yaw " + metres(start.yaw) + ")";
}

std::string contactProblem(const std::string& world_xml, const RobotDescription& robot,
                           const core::Pose2& start) {
  PhysicsSettings placed_only;
  placed_only.settle_time = 0.0;
  const Scene scene = Scene::create(world_xml, robot, start, placed_only);
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool robot1 = m->body_rootid[m->geom_bodyid[c.geom1]] == scene.baseBody();
    const bool robot2 = m->body_rootid[m->geom_bodyid[c.geom2]] == scene.baseBody();
    if (robot1 == robot2) continue;
    const int world_geom = robot1 ? c.geom2 : c.geom1;
    if (m->geom_type[world_geom] == mjGEOM_PLANE || c.dist > -kContactTolerance) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, world_geom);
    return "the robot at " + poseText(start) + " overlaps geom " +
           (name != nullptr ? "'" + std::string(name) + "'" : "#" + std::to_string(world_geom)) +
           " of " + world_xml + " by " + metres(-c.dist) + " m: the start is inside an obstacle";
  }
  return "";
}

}  // namespace

std::string footprintProblem(const core::OccupancyRaster& plan, const std::string& plan_name,
                             const RobotFootprint& footprint, const core::Pose2& start) {
  const double c = std::cos(start.yaw);
  const double s = std::sin(start.yaw);
  double min_x = start.x, max_x = start.x, min_y = start.y, max_y = start.y;
  for (const double fx : {footprint.min_x, footprint.max_x}) {
    for (const double fy : {footprint.min_y, footprint.max_y}) {
      const double x = start.x + c * fx - s * fy;
      const double y = start.y + s * fx + c * fy;
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
  }
  const double plan_max_x = plan.originX() + plan.width() * plan.resolution();
  const double plan_max_y = plan.originY() + plan.height() * plan.resolution();
  if (min_x < plan.originX() || min_y < plan.originY() || max_x > plan_max_x ||
      max_y > plan_max_y) {
    return "the robot at " + poseText(start) + " reaches beyond the floor plan " + plan_name +
           " (x " + metres(plan.originX()) + " to " + metres(plan_max_x) + ", y " +
           metres(plan.originY()) + " to " + metres(plan_max_y) +
           "): the start is outside the world";
  }
  // Cells whose centre lies inside the (rotated) footprint; the start's own cell always counts.
  const int c0 = std::max(0, plan.colOf(min_x)), c1 = std::min(plan.width() - 1, plan.colOf(max_x));
  const int r0 = std::max(0, plan.rowOf(min_y)),
            r1 = std::min(plan.height() - 1, plan.rowOf(max_y));
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      const double dx = plan.cellCenterX(col) - start.x;
      const double dy = plan.cellCenterY(row) - start.y;
      const double fx = c * dx + s * dy;
      const double fy = -s * dx + c * dy;
      const bool own_cell = col == plan.colOf(start.x) && row == plan.rowOf(start.y);
      const bool covered = fx >= footprint.min_x && fx <= footprint.max_x &&
                           fy >= footprint.min_y && fy <= footprint.max_y;
      if ((covered || own_cell) && plan.at(col, row) == core::OccupancyRaster::Cell::kOccupied) {
        return "the robot at " + poseText(start) + " covers the occupied cell at (" +
               metres(plan.cellCenterX(col)) + ", " + metres(plan.cellCenterY(row)) + ") of " +
               plan_name + ": the start is inside an obstacle";
      }
    }
  }
  return "";
}

std::string startPoseProblem(const std::string& world_xml, const std::string& floorplan_yaml,
                             const RobotDescription& robot, const core::Pose2& start) {
  if (fileExists(floorplan_yaml)) {
    return footprintProblem(core::readMapServer(floorplan_yaml), floorplan_yaml, robot.footprint,
                            start);
  }
  return contactProblem(world_xml, robot, start);
}

}  // namespace slamsim::sim
