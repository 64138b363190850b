#pragma once

#include <string>

#include "sim/MujocoModel.h"
#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::sim {

struct FloorPlanSettings {
  double resolution = 0.05;  // m per cell
  double height = 0.20;      // m, horizontal slice of the world (the 2D lidar's height)
  double margin = 0.25;      // m of free border around the geometry
};

// Ground-truth floor plan of a world: the horizontal slice of its static geometry at a given
// height, computed from the MJCF geoms themselves (boxes, cylinders, capsules, spheres,
// ellipsoids in any orientation). A cell is occupied when its centre lies inside a geom; a geom
// that covers no cell centre marks the cell holding its own centre. Planes (the floor) and geoms
// invisible to rays (alpha 0) are left out. Meshes and height fields are rejected: no exact inside
// test is implemented.
class FloorPlanRasterizer {
 public:
  explicit FloorPlanRasterizer(const FloorPlanSettings& settings) : settings_(settings) {}

  core::OccupancyRaster rasterize(const MujocoModel& world) const;

 private:
  FloorPlanSettings settings_;
};

}  // namespace slamsim::sim
