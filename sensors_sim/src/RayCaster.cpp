#include "sensors_sim/RayCaster.h"

#include <algorithm>
#include <thread>

#include "sensors_sim/EmbreeWorldScene.h"
#include "sensors_sim/RayVisibleGeoms.h"
#include "sim/Scene.h"

namespace slamsim::sensors {

const std::vector<std::pair<std::string, RayCasterBackend>>& rayCasterBackendNames() {
  static const std::vector<std::pair<std::string, RayCasterBackend>> names{
      {"embree", RayCasterBackend::kEmbree}, {"mujoco", RayCasterBackend::kMujoco}};
  return names;
}

RayCaster::RayCaster(const mjModel* model, const mjData* data, int threads,
                     RayCasterBackend backend)
    : model_(model), data_(data), threads_(std::max(1, threads)), backend_(backend) {
  rayCasterGroups(groups_);
  if (backend == RayCasterBackend::kEmbree) {
    embree_ = std::make_shared<const EmbreeWorldScene>(model, data, groups_);
  }
}

double RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  if (embree_) return embree_->cast(origin, direction);
  int geom = -1;
  return mj_ray(model_, data_, origin.data(), direction.data(), groups_, 1, -1, &geom);
}

void RayCaster::castRange(const Eigen::Vector3d& origin,
                          const std::vector<Eigen::Vector3d>& directions, size_t begin, size_t end,
                          double* out) const {
  if (embree_) {
    embree_->castRange(origin, directions.data() + begin, end - begin, out);
    return;
  }
  for (size_t i = begin; i < end; ++i) out[i - begin] = cast(origin, directions[i]);
}

void RayCaster::castAll(const Eigen::Vector3d& origin,
                        const std::vector<Eigen::Vector3d>& directions,
                        std::vector<double>& out) const {
  out.resize(directions.size());
  const size_t n = directions.size();
  if (threads_ == 1 || n < 1024) {
    castRange(origin, directions, 0, n, out.data());
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (n + threads_ - 1) / threads_;
  auto work = [&](size_t begin) {
    const size_t end = std::min(n, begin + chunk);
    if (begin < end) castRange(origin, directions, begin, end, out.data() + begin);
  };
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work, t * chunk);
  work(0);
  for (std::thread& th : pool) th.join();
}

}  // namespace slamsim::sensors
