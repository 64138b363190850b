#include "slam_core/eval/CloudDistance.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <stdexcept>

namespace slamsim::core {
namespace {

struct CloudAdaptor {
  const std::vector<Eigen::Vector3d>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
                                                 CloudAdaptor, 3>;

}  // namespace

CloudDistances cloudToReferenceDistance(const std::vector<Eigen::Vector3d>& cloud,
                                        const std::vector<Eigen::Vector3d>& reference) {
  if (reference.empty()) throw std::invalid_argument("cloud distance: empty reference cloud");
  CloudDistances result;
  if (cloud.empty()) return result;
  const CloudAdaptor adaptor{reference};
  Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::vector<double> distances;
  distances.reserve(cloud.size());
  for (const Eigen::Vector3d& p : cloud) {
    size_t index = 0;
    double squared = 0.0;
    nanoflann::KNNResultSet<double> nearest(1);
    nearest.init(&index, &squared);
    tree.findNeighbors(nearest, p.data(), nanoflann::SearchParams());
    distances.push_back(std::sqrt(squared));
  }
  result.points = distances.size();
  double sum = 0.0;
  for (double d : distances) sum += d;
  result.mean = sum / static_cast<double>(distances.size());
  // The nearest-rank 95th percentile.
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * distances.size())) - 1;
  std::nth_element(distances.begin(), distances.begin() + rank, distances.end());
  result.p95 = distances[rank];
  return result;
}

}  // namespace slamsim::core
