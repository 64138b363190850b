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
  // `sparse_surface` (empty, or one flag per point) marks the points that sample a surface
  // more sparsely than a normal needs (sparseSurfaceSamples).
  void addKeyScan(std::vector<Eigen::Vector2d> points, std::vector<bool> sparse_surface = {});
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
  // True for points without a normal that their key scan marked as sampling a surface sparsely
  // (fewer than two others within 0.25 m, on the line through their neighbouring beams' points):
  // what one-degree beams leave of a wall far away or seen at a grazing angle, where a beam
  // happened to land rather than a feature of the scene.
  bool sparseSurface(size_t i) const { return sparse_surface_[i]; }

 private:
  void rebuild();

  struct Index;
  size_t max_key_scans_;
  double voxel_;
  struct KeyScan {
    std::vector<Eigen::Vector2d> points;
    std::vector<bool> sparse_surface;
  };
  std::deque<KeyScan> key_scans_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<Eigen::Vector2d> normals_;
  std::vector<bool> has_normal_;
  std::vector<bool> sparse_surface_;
  std::unique_ptr<Index> index_;
};

// Keeps one point per voxel (the first, in input order: deterministic).
std::vector<Eigen::Vector2d> voxelDownsample(const std::vector<Eigen::Vector2d>& points,
                                             double voxel);
// The indices of the points voxelDownsample keeps, in input order.
std::vector<size_t> voxelDownsampleIndices(const std::vector<Eigen::Vector2d>& points,
                                           double voxel);

}  // namespace slamsim::core
