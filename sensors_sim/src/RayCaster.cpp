#include "sensors_sim/RayCaster.h"

#include <algorithm>
#include <thread>

#include "sim/Scene.h"

namespace slamsim::sensors {

RayCaster::RayCaster(const mjModel* model, const mjData* data, int threads)
    : model_(model), data_(data), threads_(std::max(1, threads)) {
  for (int g = 0; g < mjNGROUP; ++g) groups_[g] = g == sim::kRobotGeomGroup ? 0 : 1;
}

double RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  int geom = -1;
  return mj_ray(model_, data_, origin.data(), direction.data(), groups_, 1, -1, &geom);
}

void RayCaster::castAll(const Eigen::Vector3d& origin,
                        const std::vector<Eigen::Vector3d>& directions,
                        std::vector<double>& out) const {
  out.resize(directions.size());
  auto work = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) out[i] = cast(origin, directions[i]);
  };
  const size_t n = directions.size();
  if (threads_ == 1 || n < 1024) {
    work(0, n);
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (n + threads_ - 1) / threads_;
  for (int t = 1; t < threads_; ++t) {
    pool.emplace_back(work, std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
  }
  work(0, std::min(n, chunk));
  for (std::thread& th : pool) th.join();
}

}  // namespace slamsim::sensors
