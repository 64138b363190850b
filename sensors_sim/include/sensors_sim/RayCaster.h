#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace slamsim::sensors {

class EmbreeWorldScene;

// How rays find their first hit: Embree's bounding volume hierarchy over the world's geoms
// (EmbreeWorldScene), or MuJoCo's mj_ray, which tests every geom and is kept as the reference.
// Both give the same distances to the last bit.
enum class RayCasterBackend { kEmbree, kMujoco };

// `sensors.raycaster`'s names: "embree", "mujoco".
const std::vector<std::pair<std::string, RayCasterBackend>>& rayCasterBackendNames();

// Casts rays into the world, leaving out the robot's own geoms (geom group
// sim::kRobotGeomGroup). Planes (the floor) are always hit: mj_ray ignores groups for them.
// Batches are split over `threads` workers that write fixed slots, so results never depend on
// scheduling. Copies share one Embree scene, so a run builds it once for all its sensors.
class RayCaster {
 public:
  RayCaster(const mjModel* model, const mjData* data, int threads = 1,
            RayCasterBackend backend = RayCasterBackend::kEmbree);

  // Distance along the unit direction to the first hit, or a negative value for none.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  // out[i] = cast(origin, directions[i]).
  void castAll(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& directions,
               std::vector<double>& out) const;

  RayCasterBackend backend() const { return backend_; }

 private:
  void castRange(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& directions,
                 size_t begin, size_t end, double* out) const;

  const mjModel* model_;
  const mjData* data_;
  int threads_;
  RayCasterBackend backend_;
  mjtByte groups_[mjNGROUP];
  std::shared_ptr<const EmbreeWorldScene> embree_;  // null with the mujoco backend
};

}  // namespace slamsim::sensors
