#include "slam_core/lidar3d/VoxelMapIcp3d.h"

#include "slam_core/geometry/Se3.h"

namespace slamsim::core {

VoxelMapIcp3dResult VoxelMapIcp3d::align(const std::vector<Eigen::Vector3d>& scan,
                                         const VoxelHashMap& map, const Eigen::Isometry3d& initial,
                                         double max_distance, double kernel) const {
  VoxelMapIcp3dResult result;
  result.pose = initial;
  if (map.empty() || scan.empty()) return result;
  const double k2 = kernel * kernel;
  for (int iteration = 0; iteration < settings_.max_iterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    size_t pairs = 0;
    for (const Eigen::Vector3d& local : scan) {
      const Eigen::Vector3d p = result.pose * local;
      const auto neighbour = map.nearest(p, max_distance);
      if (!neighbour) continue;
      const Eigen::Vector3d r = p - neighbour->point;
      // A ring's arc constrains nothing the planes around it do not, and biases the rest.
      if (settings_.point_to_plane && neighbour->linear) continue;
      // The Jacobians below: a left perturbation exp(dx) * pose moves p by dt + dw x p.
      if (settings_.point_to_plane && !neighbour->normal.isZero()) {
        const Eigen::Vector3d& n = neighbour->normal;
        Eigen::Matrix<double, 1, 6> j;
        j.leftCols<3>() = n.transpose();
        j.rightCols<3>() = p.cross(n).transpose();
        const double e = n.dot(r);
        const double s = k2 + e * e;
        const double w = k2 / (s * s);
        H.noalias() += w * j.transpose() * j;
        g.noalias() += w * j.transpose() * e;
        ++pairs;
        continue;
      }
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>().setIdentity();
      J(0, 3) = 0.0, J(0, 4) = p.z(), J(0, 5) = -p.y();
      J(1, 3) = -p.z(), J(1, 4) = 0.0, J(1, 5) = p.x();
      J(2, 3) = p.y(), J(2, 4) = -p.x(), J(2, 5) = 0.0;
      const double s = k2 + r.squaredNorm();
      const double w = k2 / (s * s);  // Geman-McClure weight, up to a constant factor
      H.noalias() += w * J.transpose() * J;
      g.noalias() += w * J.transpose() * r;
      ++pairs;
    }
    result.iterations = iteration + 1;
    result.correspondences = pairs;
    if (pairs < 6) break;
    const Twist3 dx = H.ldlt().solve(-g);
    result.pose = se3Exp(dx) * result.pose;
    if (dx.norm() < settings_.convergence) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace slamsim::core
