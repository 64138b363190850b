#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

namespace slamsim::sensors {

// Which geoms the ray casters see: mj_ray's ray_eliminate with flg_static = 1 and no excluded
// body (MuJoCo 2.2.2). Geoms whose colour or material is fully transparent are out, planes and
// height fields are always in, and other geoms are in when `groups[geom_group]` is set.
bool rayVisible(const mjModel* model, int geom, const mjtByte groups[mjNGROUP]);

// Whether the geom's body can move: it or an ancestor has a joint or is a mocap body.
bool onMovingBody(const mjModel* model, int geom);

// The geom groups the ray casters see: every group but the robot's own.
void rayCasterGroups(mjtByte groups[mjNGROUP]);

// Half extents along the world axes of the geom's tight box at its pose in `data`. Meshes and
// height fields use their bounding sphere, which is loose but always contains them.
Eigen::Vector3d worldHalfExtents(const mjModel* model, const mjData* data, int geom);

}  // namespace slamsim::sensors
