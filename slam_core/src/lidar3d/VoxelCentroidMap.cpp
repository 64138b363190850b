#include "slam_core/lidar3d/VoxelCentroidMap.h"

#include <algorithm>

namespace slamsim::core {

void VoxelCentroidMap::add(const std::vector<Eigen::Vector3d>& points) {
  for (const Eigen::Vector3d& p : points) {
    Sum& s = voxels_[VoxelKey::of(p, resolution_)];
    s.total += p;
    ++s.count;
  }
}

std::vector<Eigen::Vector3f> VoxelCentroidMap::centroids() const {
  std::vector<std::pair<VoxelKey, Eigen::Vector3f>> sorted;
  sorted.reserve(voxels_.size());
  for (const auto& [key, sum] : voxels_) {
    sorted.emplace_back(key, (sum.total / static_cast<double>(sum.count)).cast<float>());
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector3f> out;
  out.reserve(sorted.size());
  for (const auto& entry : sorted) out.push_back(entry.second);
  return out;
}

}  // namespace slamsim::core
