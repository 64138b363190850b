#include "slam_core/graph/PrismNoise.h"

#include <cmath>

namespace slamsim::core {

Eigen::Matrix3d prismCovariance(const TotalStationMessage& message, const PrismNoise& noise) {
  constexpr double kArcsec = M_PI / (180.0 * 3600.0);
  const Eigen::Vector3d line = message.observation.position - message.station_position;
  const double slope = line.norm();
  const double horizontal = line.head<2>().norm();
  Eigen::Matrix3d covariance = noise.model_sigma * noise.model_sigma * Eigen::Matrix3d::Identity();
  // A prism at the instrument, or straight above it, has no line of sight to resolve.
  if (slope < 1e-6 || horizontal < 1e-6) return covariance;
  const Eigen::Vector3d along = line / slope;
  const Eigen::Vector3d across(-line.y() / horizontal, line.x() / horizontal, 0.0);
  const Eigen::Vector3d up = along.cross(across);
  const double angle = noise.angle_sigma_arcsec * kArcsec;
  const double sigma_along =
      noise.distance_sigma_mm * 1e-3 + noise.distance_sigma_ppm * 1e-6 * slope;
  const double sigma_across = angle * horizontal;
  const double sigma_up = angle * slope;
  covariance += sigma_along * sigma_along * along * along.transpose() +
                sigma_across * sigma_across * across * across.transpose() +
                sigma_up * sigma_up * up * up.transpose();
  return covariance;
}

}  // namespace slamsim::core
