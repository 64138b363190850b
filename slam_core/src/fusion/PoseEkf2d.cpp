#include "slam_core/fusion/PoseEkf2d.h"

#include <Eigen/Dense>
#include <cmath>

namespace slamsim::core {

PoseEkf2d::PoseEkf2d(const Pose2& initial, const Eigen::Matrix3d& covariance)
    : pose_(initial), P_(covariance) {}

void PoseEkf2d::predict(const Pose2& d, const Eigen::Matrix3d& Q) {
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();  // d(x (+) d)/dx
  F(0, 2) = -s * d.x - c * d.y;
  F(1, 2) = c * d.x - s * d.y;
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();  // d(x (+) d)/dd
  G(0, 0) = c;
  G(0, 1) = -s;
  G(1, 0) = s;
  G(1, 1) = c;
  pose_ = pose_.compose(d);
  P_ = F * P_ * F.transpose() + G * Q * G.transpose();
}

bool PoseEkf2d::update(const Pose2& z, const Eigen::Matrix3d& R, double gate) {
  const Eigen::Vector3d y(z.x - pose_.x, z.y - pose_.y, normalizeAngle(z.yaw - pose_.yaw));
  const Eigen::Matrix3d S = P_ + R;
  const Eigen::Matrix3d S_inv = S.inverse();
  if (y.dot(S_inv * y) > gate) return false;
  const Eigen::Matrix3d K = P_ * S_inv;
  const Eigen::Vector3d dx = K * y;
  pose_.x += dx.x();
  pose_.y += dx.y();
  pose_.yaw = normalizeAngle(pose_.yaw + dx.z());
  // Joseph form keeps P symmetric and positive.
  const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() - K;
  P_ = I_K * P_ * I_K.transpose() + K * R * K.transpose();
  return true;
}

}  // namespace slamsim::core
