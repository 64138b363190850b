#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace slamsim::sensors {

// Casts rays into the world with MuJoCo's mj_ray, leaving out the robot's own geoms (geom group
// sim::kRobotGeomGroup). Planes (the floor) are always hit: mj_ray ignores groups for them.
// Batches are split over `threads` workers that write fixed slots, so results never depend on
// scheduling.
class RayCaster {
 public:
  RayCaster(const mjModel* model, const mjData* data, int threads = 1);

  // Distance along the unit direction to the first hit, or a negative value for none.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  // out[i] = cast(origin, directions[i]).
  void castAll(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& directions,
               std::vector<double>& out) const;

 private:
  const mjModel* model_;
  const mjData* data_;
  int threads_;
  mjtByte groups_[mjNGROUP];
};

}  // namespace slamsim::sensors
