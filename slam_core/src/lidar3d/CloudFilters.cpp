#include "slam_core/lidar3d/CloudFilters.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace slamsim::core {
namespace {

// The instant rides in PCL's intensity field, which VoxelGrid averages like the coordinates.
pcl::PointCloud<pcl::PointXYZI>::Ptr toPcl(const std::vector<TimedPoint>& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  cloud->reserve(points.size());
  for (const TimedPoint& p : points) {
    pcl::PointXYZI q;
    q.x = static_cast<float>(p.position.x());
    q.y = static_cast<float>(p.position.y());
    q.z = static_cast<float>(p.position.z());
    q.intensity = static_cast<float>(p.time);
    cloud->push_back(q);
  }
  return cloud;
}

std::vector<TimedPoint> fromPcl(const pcl::PointCloud<pcl::PointXYZI>& cloud) {
  std::vector<TimedPoint> out;
  out.reserve(cloud.size());
  for (const pcl::PointXYZI& p : cloud)
    out.push_back({Eigen::Vector3d(p.x, p.y, p.z), p.intensity});
  return out;
}

std::vector<TimedPoint> untimed(const std::vector<Eigen::Vector3d>& points) {
  std::vector<TimedPoint> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back({p, 0.0});
  return out;
}

// A k-d tree over the points' float positions, the precision PCL searches in.
struct PositionAdaptor {
  const std::vector<TimedPoint>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(size_t i, size_t dim) const {
    return static_cast<float>(points[i].position[static_cast<int>(dim)]);
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using PositionTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PositionAdaptor>,
                                        PositionAdaptor, 3>;

}  // namespace

std::vector<Eigen::Vector3d> positionsOf(const std::vector<TimedPoint>& points) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const TimedPoint& p : points) out.push_back(p.position);
  return out;
}

std::vector<TimedPoint> voxelDownsample(const std::vector<TimedPoint>& points, double leaf) {
  if (points.empty()) return {};
  pcl::VoxelGrid<pcl::PointXYZI> grid;
  grid.setInputCloud(toPcl(points));
  const float f = static_cast<float>(leaf);
  grid.setLeafSize(f, f, f);
  pcl::PointCloud<pcl::PointXYZI> out;
  grid.filter(out);
  return fromPcl(out);
}

std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double leaf) {
  return positionsOf(voxelDownsample(untimed(points), leaf));
}

std::vector<TimedPoint> removeStatisticalOutliers(const std::vector<TimedPoint>& points,
                                                  int neighbours, double std_ratio) {
  if (neighbours <= 0 || points.size() <= static_cast<size_t>(neighbours)) return points;
  // pcl::StatisticalOutlierRemoval's rule, step for step, on a nanoflann tree: PCL's own
  // search (FLANN) opens an OpenMP region for every query, which made this filter a third
  // of a run's time. CloudFiltersTest.OutlierRemovalKeepsWhatPclKeeps holds the two equal.
  const PositionAdaptor adaptor{points};
  PositionTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const size_t k = static_cast<size_t>(neighbours) + 1;  // the point itself comes first
  std::vector<size_t> index(k);
  std::vector<float> squared(k);
  std::vector<float> mean_distance(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const float query[3] = {static_cast<float>(points[i].position.x()),
                            static_cast<float>(points[i].position.y()),
                            static_cast<float>(points[i].position.z())};
    nanoflann::KNNResultSet<float> result(k);
    result.init(index.data(), squared.data());
    tree.findNeighbors(result, query, nanoflann::SearchParams());
    double sum = 0.0;
    for (size_t n = 1; n < k; ++n) sum += std::sqrt(squared[n]);
    mean_distance[i] = static_cast<float>(sum / neighbours);
  }
  double sum = 0.0, sum_squares = 0.0;
  for (float d : mean_distance) {
    sum += d;
    sum_squares += static_cast<double>(d) * d;
  }
  const double n = static_cast<double>(points.size());
  const double mean = sum / n;
  // Rounding can leave the variance a hair below zero when every distance is the same.
  const double deviation = std::sqrt(std::max(0.0, (sum_squares - sum * sum / n) / (n - 1.0)));
  const double threshold = mean + std_ratio * deviation;
  std::vector<TimedPoint> kept;
  kept.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (mean_distance[i] <= threshold) kept.push_back(points[i]);
  }
  return kept;
}

std::vector<Eigen::Vector3d> removeStatisticalOutliers(const std::vector<Eigen::Vector3d>& points,
                                                       int neighbours, double std_ratio) {
  return positionsOf(removeStatisticalOutliers(untimed(points), neighbours, std_ratio));
}

}  // namespace slamsim::core
