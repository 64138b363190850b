#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "slam_core/lidar3d/VoxelKey.h"

namespace slamsim::core {

// A scan-to-map odometry's local map: points in voxels of a hash table, at most a few per
// voxel, so the map's density stays bounded however often a place is seen, and a nearest
// neighbour is found by looking at the 27 voxels around a query. Voxels far behind the robot
// are dropped, so memory follows the sensor's range, not the distance driven.
//
// Results never depend on the table's iteration order: searches visit voxels by key, points
// within a voxel in insertion order, and points() sorts by key.
class VoxelHashMap {
 public:
  VoxelHashMap(double voxel_size, int max_points_per_voxel);

  // Adds points (map frame) to voxels that are not full yet, and refits the normals of the
  // voxels that changed.
  void add(const std::vector<Eigen::Vector3d>& points);
  // Drops every voxel whose first point lies farther than `distance` from `centre`.
  void removeFarFrom(const Eigen::Vector3d& centre, double distance);

  struct Neighbour {
    Eigen::Vector3d point;
    double distance = 0.0;
    // The surface normal at the point when its voxel's points lie on a plane; zero otherwise.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    // The points of the voxel lie along one line: a single ring's arc (or an edge), which
    // fixes nothing along the ring and pulls a scan towards where past rings fell.
    bool linear = false;
  };
  // The map point nearest `query` among the 27 voxels around it, when there is one within
  // `max_distance` (voxels that cannot hold such a point are not looked up).
  std::optional<Neighbour> nearest(
      const Eigen::Vector3d& query,
      double max_distance = std::numeric_limits<double>::infinity()) const;

  bool empty() const { return voxels_.empty(); }
  size_t voxelCount() const { return voxels_.size(); }
  size_t pointCount() const;
  // Every point, voxels in key order.
  std::vector<Eigen::Vector3d> points() const;

 private:
  double voxel_size_;
  size_t max_points_;
  struct Voxel {
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    bool linear = false;
  };
  // Fits a plane to the voxel's points (PCA); a voxel holding an edge, a corner or too few
  // points keeps a zero normal, and its points are matched point to point.
  static void fitNormal(Voxel& voxel);
  std::unordered_map<VoxelKey, Voxel, VoxelKeyHash> voxels_;
};

}  // namespace slamsim::core
