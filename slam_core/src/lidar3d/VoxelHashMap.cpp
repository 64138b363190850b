#include "slam_core/lidar3d/VoxelHashMap.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace slamsim::core {

VoxelHashMap::VoxelHashMap(double voxel_size, int max_points_per_voxel)
    : voxel_size_(voxel_size),
      max_points_(static_cast<size_t>(std::max(1, max_points_per_voxel))) {}

void VoxelHashMap::fitNormal(Voxel& voxel) {
  voxel.normal.setZero();
  voxel.linear = false;
  const size_t n = voxel.points.size();
  if (n < 3) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : voxel.points) mean += p;
  mean /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : voxel.points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d values = eigen.eigenvalues();  // ascending
  // Planar: the points spread in two directions (a single ring's arc is a line, whose
  // "normal" would be any direction across it), and the spread across the plane is small
  // against the spread within it.
  if (values(1) <= 0.1 * values(2)) {
    voxel.linear = true;
  } else if (values(0) < 0.1 * values(1)) {
    voxel.normal = eigen.eigenvectors().col(0);
  }
}

void VoxelHashMap::add(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Voxel*> changed;
  for (const Eigen::Vector3d& p : points) {
    Voxel& voxel = voxels_[VoxelKey::of(p, voxel_size_)];
    if (voxel.points.size() >= max_points_) continue;
    voxel.points.push_back(p);
    changed.push_back(&voxel);
  }
  // Pointers stay valid: an unordered_map never moves its elements on insertion.
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  for (Voxel* voxel : changed) fitNormal(*voxel);
}

void VoxelHashMap::removeFarFrom(const Eigen::Vector3d& centre, double distance) {
  const double limit = distance * distance;
  for (auto it = voxels_.begin(); it != voxels_.end();) {
    if ((it->second.points.front() - centre).squaredNorm() > limit) {
      it = voxels_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<VoxelHashMap::Neighbour> VoxelHashMap::nearest(const Eigen::Vector3d& query,
                                                             double max_distance) const {
  const VoxelKey centre = VoxelKey::of(query, voxel_size_);
  // Where the query sits inside its voxel, per axis, to bound the distance to each neighbour.
  const Eigen::Vector3d low(centre.x * voxel_size_, centre.y * voxel_size_, centre.z * voxel_size_);
  const Eigen::Vector3d below = query - low;
  const Eigen::Vector3d above = Eigen::Vector3d::Constant(voxel_size_) - below;
  double best = max_distance * max_distance;
  const Eigen::Vector3d* found = nullptr;
  const Voxel* found_in = nullptr;
  auto gap = [&](int axis, int offset) {
    return offset < 0 ? below[axis] : (offset > 0 ? above[axis] : 0.0);
  };
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const double gx = gap(0, dx), gy = gap(1, dy), gz = gap(2, dz);
        if (gx * gx + gy * gy + gz * gz > best) continue;
        const auto it = voxels_.find({centre.x + dx, centre.y + dy, centre.z + dz});
        if (it == voxels_.end()) continue;
        for (const Eigen::Vector3d& p : it->second.points) {
          const double d = (p - query).squaredNorm();
          if (d < best) {
            best = d;
            found = &p;
            found_in = &it->second;
          }
        }
      }
    }
  }
  if (found == nullptr) return std::nullopt;
  return Neighbour{*found, std::sqrt(best), found_in->normal, found_in->linear};
}

size_t VoxelHashMap::pointCount() const {
  size_t n = 0;
  for (const auto& [key, voxel] : voxels_) n += voxel.points.size();
  return n;
}

std::vector<Eigen::Vector3d> VoxelHashMap::points() const {
  std::vector<const std::pair<const VoxelKey, Voxel>*> sorted;
  sorted.reserve(voxels_.size());
  for (const auto& entry : voxels_) sorted.push_back(&entry);
  std::sort(sorted.begin(), sorted.end(),
            [](const auto* a, const auto* b) { return a->first < b->first; });
  std::vector<Eigen::Vector3d> out;
  for (const auto* entry : sorted)
    out.insert(out.end(), entry->second.points.begin(), entry->second.points.end());
  return out;
}

}  // namespace slamsim::core
