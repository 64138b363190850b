#pragma once

#include <Eigen/Core>
#include <vector>

namespace slamsim::core {

// How far a map's points lie from a reference cloud (a 3D map against a cloud sampled from
// the world's geometry).
struct CloudDistances {
  size_t points = 0;
  double mean = 0.0;  // m, distance of each point to its nearest reference point
  double p95 = 0.0;   // m, 95th percentile of the same
};

// Nearest-neighbour distances through a k-d tree over `reference` (nanoflann). Throws
// std::invalid_argument for an empty reference; an empty cloud gives zero points.
CloudDistances cloudToReferenceDistance(const std::vector<Eigen::Vector3d>& cloud,
                                        const std::vector<Eigen::Vector3d>& reference);

}  // namespace slamsim::core
