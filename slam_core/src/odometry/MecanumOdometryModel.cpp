#include "slam_core/odometry/MecanumOdometryModel.h"

#include <cmath>

namespace slamsim::core {

Eigen::Matrix3d MecanumOdometryModel::covariance(const Pose2& d) const {
  const double distance = std::hypot(d.x, d.y);
  const double angle = std::abs(d.yaw);
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  const double sx = 0.02 * std::abs(d.x) + 0.01 * std::abs(d.y) + 1e-4;
  const double sy = 0.04 * std::abs(d.y) + 0.01 * std::abs(d.x) + 1e-4;
  // Heading: rotation slips (3 % slow, measured), and driving straight the rollers wobble the
  // base by +-0.017 rad that the wheels never see (measured on the corridor run): per 1 cm
  // increment 1 mrad, a random walk of 0.01 rad per sqrt(m).
  const double st = 0.03 * angle + 0.1 * distance + 1e-4;
  Q.diagonal() << sx * sx, sy * sy, st * st;
  return Q;
}

}  // namespace slamsim::core
