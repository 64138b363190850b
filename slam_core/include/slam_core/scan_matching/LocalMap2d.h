#pragma once

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

namespace slamsim::core {

// The points of the last few key scans in the map frame, with a surface normal per point and
// a k-d tree for nearest-neighbour queries; what a new scan is matched against.
class LocalMap2d {
 public:
  explicit LocalMap2d(size_t max_key_scans = 20, double voxel = 0.05);
  ~LocalMap2d();
  LocalMap2d(LocalMap2d&&) noexcept;
  LocalMap2d& operator=(LocalMap2d&&) noexcept;

  // Adds a key scan (points already in the map frame); the oldest beyond the limit drops out.
  void addKeyScan(std::vector<Eigen::Vector2d> points);
  // Drops the key scans' points for which `drop` holds (what moved away); returns how many went.
  size_t removeIf(const std::function<bool(const Eigen::Vector2d&)>& drop);
  bool empty() const { return points_.empty(); }
  size_t size() const { return points_.size(); }

  // Nearest map point within max_distance: its index, or -1.
  long nearest(const Eigen::Vector2d& query, double max_distance) const;
  const Eigen::Vector2d& point(size_t i) const { return points_[i]; }
  const Eigen::Vector2d& normal(size_t i) const { return normals_[i]; }
  // False for points whose neighbourhood is not line-like (isolated or a blob).
  bool hasNormal(size_t i) const { return has_normal_[i]; }

 private:
  void rebuild();

  struct Index;
  size_t max_key_scans_;
  double voxel_;
  std::deque<std::vector<Eigen::Vector2d>> key_scans_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<Eigen::Vector2d> normals_;
  std::vector<bool> has_normal_;
  std::unique_ptr<Index> index_;
};

// Keeps one point per voxel (the first, in input order: deterministic).
std::vector<Eigen::Vector2d> voxelDownsample(const std::vector<Eigen::Vector2d>& points,
                                             double voxel);

}  // namespace slamsim::core
