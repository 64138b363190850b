#include "slam_core/scan_matching/PointToLineIcp.h"

#include <Eigen/Dense>
#include <cmath>

namespace slamsim::core {

IcpResult matchPointToLine(const std::vector<Eigen::Vector2d>& scan_points, const LocalMap2d& map,
                           const Pose2& guess, const IcpSettings& settings, const IcpPrior* prior) {
  IcpResult result;
  result.pose = guess;
  if (map.empty() || scan_points.empty()) return result;
  Pose2 pose = guess;
  for (int it = 0; it < settings.max_iterations; ++it) {
    // Correspondence radius shrinks as the estimate improves (coarse to fine).
    const double progress = std::min(1.0, it / (settings.max_iterations * 2.0 / 3.0));
    const double radius = settings.max_correspondence +
                          progress * (settings.min_correspondence - settings.max_correspondence);
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int matches = 0;
    double weighted_sq = 0.0, weight_sum = 0.0;
    for (const Eigen::Vector2d& p : scan_points) {
      const Eigen::Vector2d world(c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y);
      const long j = map.nearest(world, radius);
      if (j < 0) continue;
      const size_t k = static_cast<size_t>(j);
      // A map point on a sparsely sampled surface is where a beam happened to land; the nearest
      // scan point is the same beam's, so a point-to-point pairing follows the beams, which move
      // with the sensor, and pulls the scan back to where the map's scan was taken (a
      // corridor's axis gives the scene too little to outweigh that: a front end starting there
      // held still while the robot drove 1.2 m). It says nothing about the scene; isolated
      // points that are features (a pole, a chair leg, a corner far off) still pair.
      if (map.sparseSurface(k)) continue;
      // d(world)/d(yaw) = (-s px - c py, c px - s py)
      const Eigen::Vector2d dyaw(-s * p.x() - c * p.y(), c * p.x() - s * p.y());
      if (map.hasNormal(k)) {
        const Eigen::Vector2d& n = map.normal(k);
        const double r = n.dot(world - map.point(k));
        const Eigen::Vector3d J(n.x(), n.y(), n.dot(dyaw));
        const double w = std::abs(r) <= settings.huber ? 1.0 : settings.huber / std::abs(r);
        H += w * J * J.transpose();
        g += w * J * r;
        weighted_sq += w * r * r;
        weight_sum += w;
      } else {
        // Clutter without a line-like neighbourhood: point-to-point, both coordinates.
        const Eigen::Vector2d r = world - map.point(k);
        Eigen::Matrix<double, 2, 3> J;
        J << 1.0, 0.0, dyaw.x(), 0.0, 1.0, dyaw.y();
        const double norm = r.norm();
        const double w = norm <= settings.huber ? 1.0 : settings.huber / norm;
        H += w * J.transpose() * J;
        g += w * J.transpose() * r;
        weighted_sq += w * r.squaredNorm();
        weight_sum += w;
      }
      ++matches;
    }
    result.matches = matches;
    result.iterations = it + 1;
    if (matches < settings.min_matches) break;
    if (prior) {
      const Eigen::Vector3d r(pose.x - prior->pose.x, pose.y - prior->pose.y,
                              normalizeAngle(pose.yaw - prior->pose.yaw));
      H += prior->information;
      g += prior->information * r;
    }
    result.rms = std::sqrt(weighted_sq / weight_sum);
    const double sigma2 = std::max(weighted_sq / std::max(1, matches - 3), 1e-6);
    result.covariance = sigma2 * (H + 1e-9 * Eigen::Matrix3d::Identity()).inverse();
    const Eigen::Vector3d delta = -H.ldlt().solve(g);
    if (!delta.allFinite()) break;
    pose.x += delta.x();
    pose.y += delta.y();
    pose.yaw = normalizeAngle(pose.yaw + delta.z());
    if (delta.head<2>().norm() < settings.convergence && std::abs(delta.z()) < settings.convergence)
      break;
  }
  result.ok = result.matches >= settings.min_matches;
  if (result.ok) result.pose = pose;
  return result;
}

}  // namespace slamsim::core
