#include "slam_core/odometry/DifferentialDriveOdometryModel.h"

#include <algorithm>
#include <cmath>

namespace slamsim::core {
namespace {

// An increment as a differential drive makes it: turn by rot1, drive `translation` (negative
// when reversing), turn by rot2, plus the `sideways` motion such a base cannot make.
struct DriveDecomposition {
  double rot1 = 0.0;
  double translation = 0.0;
  double rot2 = 0.0;
  double sideways = 0.0;
};

DriveDecomposition decompose(const Pose2& d) {
  DriveDecomposition m;
  // The direction of travel, forwards or backwards (table 5.6 takes atan2 of the motion, so a
  // reversing base would turn by pi and back).
  const double travel = d.x < 0.0 ? std::atan2(-d.y, -d.x) : std::atan2(d.y, d.x);
  m.rot1 = std::clamp(travel, std::min(0.0, d.yaw), std::max(0.0, d.yaw));
  const double c = std::cos(m.rot1), s = std::sin(m.rot1);
  m.translation = c * d.x + s * d.y;
  m.sideways = -s * d.x + c * d.y;
  m.rot2 = d.yaw - m.rot1;
  return m;
}

}  // namespace

Eigen::Matrix3d DifferentialDriveOdometryModel::covariance(const Pose2& d) const {
  const DriveDecomposition m = decompose(d);
  const double r1 = m.rot1 * m.rot1, r2 = m.rot2 * m.rot2, t = m.translation * m.translation;
  // Table 5.6: the variances of rot1, translation, rot2.
  const Eigen::Vector3d variances(noise_.alpha1 * r1 + noise_.alpha2 * t,
                                  noise_.alpha3 * t + noise_.alpha4 * (r1 + r2),
                                  noise_.alpha1 * r2 + noise_.alpha2 * t);
  const double c = std::cos(m.rot1), s = std::sin(m.rot1);
  Eigen::Matrix3d J;                // d(x, y, yaw) / d(rot1, translation, rot2)
  J << -m.translation * s, c, 0.0,  //
      m.translation * c, s, 0.0,    //
      1.0, 0.0, 1.0;
  Eigen::Matrix3d Q = J * variances.asDiagonal() * J.transpose();
  const Eigen::Vector3d across(-s, c, 0.0);  // perpendicular to the travel
  const double slip = noise_.lateral * m.sideways;
  Q += slip * slip * across * across.transpose();
  const double xy = noise_.floor_xy * noise_.floor_xy, yaw = noise_.floor_yaw * noise_.floor_yaw;
  Q.diagonal() += Eigen::Vector3d(xy, xy, yaw);
  return Q;
}

}  // namespace slamsim::core
