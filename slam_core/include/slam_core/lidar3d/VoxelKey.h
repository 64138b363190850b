#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace slamsim::core {

// The integer cell of a cubic voxel grid a point falls in.
struct VoxelKey {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator<(const VoxelKey& o) const {
    return x != o.x ? x < o.x : (y != o.y ? y < o.y : z < o.z);
  }
  static VoxelKey of(const Eigen::Vector3d& p, double voxel_size) {
    return {static_cast<std::int32_t>(std::floor(p.x() / voxel_size)),
            static_cast<std::int32_t>(std::floor(p.y() / voxel_size)),
            static_cast<std::int32_t>(std::floor(p.z() / voxel_size))};
  }
};

struct VoxelKeyHash {
  // The spatial hash of Teschner et al. 2003 (three large primes).
  size_t operator()(const VoxelKey& k) const {
    return static_cast<size_t>((static_cast<std::uint32_t>(k.x) * 73856093u) ^
                               (static_cast<std::uint32_t>(k.y) * 19349669u) ^
                               (static_cast<std::uint32_t>(k.z) * 83492791u));
  }
};

}  // namespace slamsim::core
