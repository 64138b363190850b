#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "slam_core/lidar3d/VoxelHashMap.h"

namespace slamsim::core {

struct VoxelMapIcp3dSettings {
  // Point to plane where the map point's voxel is planar (fast convergence, no pull towards
  // where past scans' rings happened to fall); point to point everywhere is KISS-ICP's own.
  bool point_to_plane = true;
  int max_iterations = 50;
  double convergence = 1e-4;  // stop when an update's norm (m and rad together) is below this
};

struct VoxelMapIcp3dResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int iterations = 0;
  size_t correspondences = 0;  // in the last iteration
  bool converged = false;
};

// Registers a scan to a voxel map by ICP: every scan point is paired with its nearest map
// point when it lies within `max_distance`, and the pose is refined by Gauss-Newton steps on
// SE(3) with the Geman-McClure kernel of scale `kernel`, which lets residuals well beyond the
// kernel (moved objects, the wrong pillar) fade out instead of pulling the pose (KISS-ICP,
// Vizzo et al. 2023). With point_to_plane, the residual is the distance to the map point's
// plane where its voxel is planar, a voxel whose points lie along a line (one ring's arc) is
// not used, and the rest are matched point to point.
class VoxelMapIcp3d {
 public:
  explicit VoxelMapIcp3d(const VoxelMapIcp3dSettings& settings = {}) : settings_(settings) {}

  // `scan` in the frame whose map pose is sought; `initial` that frame's predicted map pose.
  VoxelMapIcp3dResult align(const std::vector<Eigen::Vector3d>& scan, const VoxelHashMap& map,
                            const Eigen::Isometry3d& initial, double max_distance,
                            double kernel) const;

 private:
  VoxelMapIcp3dSettings settings_;
};

}  // namespace slamsim::core
