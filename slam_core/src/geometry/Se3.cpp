#include "slam_core/geometry/Se3.h"

#include <cmath>

namespace slamsim::core {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

// Below this angle the series forms are used: the closed forms divide by powers of it.
constexpr double kSmallAngle = 1e-6;

}  // namespace

Eigen::Isometry3d se3Exp(const Twist3& twist) {
  const Eigen::Vector3d v = twist.head<3>();
  const Eigen::Vector3d w = twist.tail<3>();
  const double theta = w.norm();
  const Eigen::Matrix3d W = hat(w);
  Eigen::Matrix3d V;
  Eigen::Matrix3d R;
  if (theta < kSmallAngle) {
    R = Eigen::Matrix3d::Identity() + W + 0.5 * W * W;
    V = Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  } else {
    R = Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
    const double t2 = theta * theta;
    V = Eigen::Matrix3d::Identity() + (1.0 - std::cos(theta)) / t2 * W +
        (theta - std::sin(theta)) / (t2 * theta) * W * W;
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R;
  out.translation() = V * v;
  return out;
}

Twist3 se3Log(const Eigen::Isometry3d& motion) {
  const Eigen::AngleAxisd aa(motion.rotation());
  const double theta = aa.angle();
  const Eigen::Vector3d w = theta * aa.axis();
  const Eigen::Matrix3d W = hat(w);
  Eigen::Matrix3d V_inv;
  if (theta < kSmallAngle) {
    V_inv = Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 12.0;
  } else {
    const double half = 0.5 * theta;
    const double c = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
    V_inv = Eigen::Matrix3d::Identity() - 0.5 * W + c * W * W;
  }
  Twist3 out;
  out.head<3>() = V_inv * motion.translation();
  out.tail<3>() = w;
  return out;
}

}  // namespace slamsim::core
