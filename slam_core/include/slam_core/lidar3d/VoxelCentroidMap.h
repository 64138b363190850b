#pragma once

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

#include "slam_core/lidar3d/VoxelHashMap.h"

namespace slamsim::core {

// A whole run's 3D map at a fixed resolution: every registered point falls into a voxel, and
// the map keeps each voxel's centroid, so the map's size follows the area mapped, not the
// number of scans, and range noise averages out. Written as map.pcd.
class VoxelCentroidMap {
 public:
  explicit VoxelCentroidMap(double resolution) : resolution_(resolution) {}

  void add(const std::vector<Eigen::Vector3d>& points);
  size_t size() const { return voxels_.size(); }
  // One centroid per voxel, voxels in key order (the same map gives the same bytes).
  std::vector<Eigen::Vector3f> centroids() const;

 private:
  struct Sum {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    long count = 0;
  };
  double resolution_;
  std::unordered_map<VoxelKey, Sum, VoxelKeyHash> voxels_;
};

}  // namespace slamsim::core
