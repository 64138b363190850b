#include "slam_core/scan_matching/LocalMap2d.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <nanoflann.hpp>
#include <utility>

namespace slamsim::core {

namespace {

struct PointsAdaptor {
  const std::vector<Eigen::Vector2d>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                        PointsAdaptor, 2, size_t>;

}  // namespace

struct LocalMap2d::Index {
  PointsAdaptor adaptor;
  KdTree tree;
  explicit Index(const std::vector<Eigen::Vector2d>* points)
      : adaptor{points}, tree(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

std::vector<size_t> voxelDownsampleIndices(const std::vector<Eigen::Vector2d>& points,
                                           double voxel) {
  std::map<std::pair<long, long>, bool> seen;  // ordered: no hash-order dependence
  std::vector<size_t> kept;
  for (size_t i = 0; i < points.size(); ++i) {
    const std::pair<long, long> key{static_cast<long>(std::floor(points[i].x() / voxel)),
                                    static_cast<long>(std::floor(points[i].y() / voxel))};
    if (seen.emplace(key, true).second) kept.push_back(i);
  }
  return kept;
}

std::vector<Eigen::Vector2d> voxelDownsample(const std::vector<Eigen::Vector2d>& points,
                                             double voxel) {
  std::vector<Eigen::Vector2d> out;
  for (size_t i : voxelDownsampleIndices(points, voxel)) out.push_back(points[i]);
  return out;
}

LocalMap2d::LocalMap2d(size_t max_key_scans, double voxel)
    : max_key_scans_(max_key_scans), voxel_(voxel) {}
LocalMap2d::~LocalMap2d() = default;
LocalMap2d::LocalMap2d(LocalMap2d&& other) noexcept { *this = std::move(other); }

LocalMap2d& LocalMap2d::operator=(LocalMap2d&& other) noexcept {
  max_key_scans_ = other.max_key_scans_;
  voxel_ = other.voxel_;
  key_scans_ = std::move(other.key_scans_);
  points_ = std::move(other.points_);
  normals_ = std::move(other.normals_);
  has_normal_ = std::move(other.has_normal_);
  sparse_surface_ = std::move(other.sparse_surface_);
  index_ = std::move(other.index_);
  // The k-d tree reads the points through a pointer to the owning map's vector, which is now
  // this one's; left alone it would read the moved-from (or destroyed) map.
  if (index_) index_->adaptor.points = &points_;
  return *this;
}

void LocalMap2d::addKeyScan(std::vector<Eigen::Vector2d> points, std::vector<bool> sparse_surface) {
  sparse_surface.resize(points.size(), false);
  key_scans_.push_back({std::move(points), std::move(sparse_surface)});
  while (key_scans_.size() > max_key_scans_) key_scans_.pop_front();
  rebuild();
}

size_t LocalMap2d::removeIf(const std::function<bool(const Eigen::Vector2d&)>& drop) {
  size_t removed = 0;
  for (KeyScan& scan : key_scans_) {
    size_t kept = 0;
    for (size_t i = 0; i < scan.points.size(); ++i) {
      if (drop(scan.points[i])) continue;
      scan.points[kept] = scan.points[i];
      scan.sparse_surface[kept] = scan.sparse_surface[i];
      ++kept;
    }
    removed += scan.points.size() - kept;
    scan.points.resize(kept);
    scan.sparse_surface.resize(kept);
  }
  if (removed > 0) rebuild();
  return removed;
}

void LocalMap2d::rebuild() {
  std::vector<Eigen::Vector2d> all;
  std::vector<bool> all_sparse;
  // Newest scans first, so the voxel filter keeps the most recent evidence.
  for (auto it = key_scans_.rbegin(); it != key_scans_.rend(); ++it) {
    all.insert(all.end(), it->points.begin(), it->points.end());
    all_sparse.insert(all_sparse.end(), it->sparse_surface.begin(), it->sparse_surface.end());
  }
  const std::vector<size_t> kept = voxelDownsampleIndices(all, voxel_);
  points_.clear();
  std::vector<bool> sampled_sparsely;
  for (size_t i : kept) {
    points_.push_back(all[i]);
    sampled_sparsely.push_back(all_sparse[i]);
  }
  index_ = std::make_unique<Index>(&points_);
  normals_.assign(points_.size(), Eigen::Vector2d::Zero());
  has_normal_.assign(points_.size(), false);
  sparse_surface_.assign(points_.size(), false);
  // Normal of each point: the minor axis of its neighbourhood within 0.25 m (least squares line).
  const double radius2 = 0.25 * 0.25;
  std::vector<std::pair<size_t, double>> found;
  for (size_t i = 0; i < points_.size(); ++i) {
    found.clear();
    const double query[2] = {points_[i].x(), points_[i].y()};
    index_->tree.radiusSearch(query, radius2, found, nanoflann::SearchParams(32, 0.0f, false));
    if (found.size() < 3) {
      // Too few neighbours for a normal, and its scan saw it on a line through its neighbouring
      // beams: a surface sampled too sparsely by the beams of the few scans that saw it here.
      sparse_surface_[i] = sampled_sparsely[i];
      continue;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& f : found) mean += points_[f.first];
    mean /= static_cast<double>(found.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& f : found) {
      const Eigen::Vector2d d = points_[f.first] - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    // Line-like: the spread across the line is much smaller than along it.
    if (eig.eigenvalues()(0) > 0.1 * eig.eigenvalues()(1)) continue;
    normals_[i] = eig.eigenvectors().col(0).normalized();
    has_normal_[i] = true;
  }
}

long LocalMap2d::nearest(const Eigen::Vector2d& query, double max_distance) const {
  if (!index_ || points_.empty()) return -1;
  size_t index = 0;
  double distance2 = 0.0;
  nanoflann::KNNResultSet<double, size_t> result(1);
  result.init(&index, &distance2);
  const double q[2] = {query.x(), query.y()};
  index_->tree.findNeighbors(result, q, nanoflann::SearchParams());
  if (distance2 > max_distance * max_distance) return -1;
  return static_cast<long>(index);
}

}  // namespace slamsim::core
