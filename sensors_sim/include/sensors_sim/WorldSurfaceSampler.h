#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace slamsim::sensors {

// How densely, and where, sampleWorldSurfaces covers the world's surfaces.
struct SurfaceSampling {
  // Largest step between neighbouring samples along a surface, in metres (> 0).
  double spacing = 0.05;
  // Only points inside this box (faces included) are kept. An empty box (the default) means the
  // whole world, which is only possible without planes: a plane may be infinite, so a world
  // with one needs a region.
  Eigen::AlignedBox3d region;
};

// A ground-truth point cloud of the world's surfaces, to score 3D lidar maps against (distance
// from each map point to its nearest sample).
//
// The geoms sampled are those the ray casters see on static bodies: rayVisible with the
// RayCaster's groups (every group but the robot's, sim::kRobotGeomGroup; planes always in;
// transparent geoms out) and not onMovingBody, at their poses in `data` (after mj_forward).
//
// Sampling is deterministic. Each planar face (box faces, planes) gets a regular grid of cells no
// larger than `spacing` with a point at each cell's centre; the grid spans the whole face, so a
// region only drops points, never moves them. A plane is the part of its rectangle (infinite
// along an axis whose half size is 0) that the region covers; along an infinite axis its cells
// are exactly `spacing`, centred at (k + 1/2) spacing from the plane's origin. Spheres,
// ellipsoids, cylinder and capsule sides, capsule caps and cylinder caps (discs, in rings) get
// parametric grids whose steps along the surface are at most `spacing`.
//
// Points of faces that lie inside another geom (the bottom face of a box resting on the floor,
// a wall's end inside the wall it meets) are kept. No ray reaches them, but they lie on or
// inside solid geometry, so for a map point outside the solids they are never nearer than the
// true surface by more than about one spacing.
//
// Order: geom index, then face order within a geom (box: +x, -x, +y, -y, +z, -z in its own
// frame; cylinder: side, +z cap, -z cap; capsule: side, +z end, -z end).
//
// Throws std::invalid_argument for a spacing that is not positive and finite, for a plane with
// an empty region, for a mesh or height field (naming the geom and its type) whose bounding box
// meets the region (any, when the region is empty), and for a face that would need more than 10^8
// points.
std::vector<Eigen::Vector3f> sampleWorldSurfaces(const mjModel* model, const mjData* data,
                                                 const SurfaceSampling& sampling);

// The box around every geom sampleWorldSurfaces would sample, planes left out (a floor plane
// is infinite): the world's extent, a region for sampling a whole world.
Eigen::AlignedBox3d worldSurfaceBounds(const mjModel* model, const mjData* data);

}  // namespace slamsim::sensors
