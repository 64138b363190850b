#include "slam_core/fusion/InertialOdometryEkf2d.h"

#include <Eigen/Dense>
#include <cmath>

namespace slamsim::core {
namespace {

enum Index {
  kX = 0,
  kY,
  kYaw,
  kVx,
  kVy,
  kGyroBias,
  kAccelBiasX,
  kAccelBiasY,
  kCloneX,
  kCloneY,
  kCloneYaw
};

}  // namespace

InertialOdometryEkf2d::InertialOdometryEkf2d(const Pose2& initial, double pose_sigma,
                                             const InertialNoise& noise)
    : noise_(noise) {
  x_.setZero();
  x_(kX) = initial.x;
  x_(kY) = initial.y;
  x_(kYaw) = initial.yaw;
  Vector sigma;
  sigma << pose_sigma, pose_sigma, pose_sigma, noise.initial_velocity_sigma,
      noise.initial_velocity_sigma, noise.initial_gyro_bias_sigma, noise.initial_accel_bias_sigma,
      noise.initial_accel_bias_sigma, 0.0, 0.0, 0.0;
  P_ = sigma.cwiseProduct(sigma).asDiagonal();
  clonePose();
}

void InertialOdometryEkf2d::clonePose() {
  x_.segment<3>(kCloneX) = x_.segment<3>(kX);
  P_.middleRows<3>(kCloneX) = P_.topRows<3>();
  P_.middleCols<3>(kCloneX) = P_.leftCols<3>();
}

void InertialOdometryEkf2d::predict(double gyro_z, const Eigen::Vector2d& accel_xy, double dt) {
  if (dt <= 0.0) return;
  const double yaw = x_(kYaw);
  const double vx = x_(kVx), vy = x_(kVy);
  const double w = gyro_z - x_(kGyroBias);
  const Eigen::Vector2d a = accel_xy - x_.segment<2>(kAccelBiasX);
  // Position moves with the heading at mid-interval (second order in the turn).
  const double mid = yaw + 0.5 * w * dt;
  const double c = std::cos(mid), s = std::sin(mid);

  Matrix F = Matrix::Identity();
  // d(position)/d(yaw) and /d(gyro bias) through the mid-interval heading.
  const Eigen::Vector2d dp_dheading(-s * vx - c * vy, c * vx - s * vy);
  F.block<2, 1>(kX, kYaw) = dp_dheading * dt;
  F.block<2, 1>(kX, kGyroBias) = -0.5 * dt * dt * dp_dheading;
  F(kX, kVx) = c * dt;
  F(kX, kVy) = -s * dt;
  F(kY, kVx) = s * dt;
  F(kY, kVy) = c * dt;
  F(kYaw, kGyroBias) = -dt;
  // Body velocity: dv/dt = a - w x v = (ax + w vy, ay - w vx).
  F(kVx, kVy) = w * dt;
  F(kVy, kVx) = -w * dt;
  F(kVx, kGyroBias) = -vy * dt;
  F(kVy, kGyroBias) = vx * dt;
  F(kVx, kAccelBiasX) = -dt;
  F(kVy, kAccelBiasY) = -dt;

  // Continuous white noise integrated over dt: rate noise on yaw (and on the rotating-frame
  // term of the velocity), acceleration noise on velocity, random walks on the biases.
  Eigen::Matrix<double, kStates, 2> G = Eigen::Matrix<double, kStates, 2>::Zero();
  G(kYaw, 0) = 1.0;
  G(kVx, 0) = vy;
  G(kVy, 0) = -vx;
  Matrix Q = G * (noise_.gyro_noise_density * noise_.gyro_noise_density * dt) * G.transpose();
  const double qa = noise_.accel_noise_density * noise_.accel_noise_density * dt;
  Q(kVx, kVx) += qa;
  Q(kVy, kVy) += qa;
  Q(kGyroBias, kGyroBias) += noise_.gyro_bias_walk * noise_.gyro_bias_walk * dt;
  const double qba = noise_.accel_bias_walk * noise_.accel_bias_walk * dt;
  Q(kAccelBiasX, kAccelBiasX) += qba;
  Q(kAccelBiasY, kAccelBiasY) += qba;

  x_(kX) += (c * vx - s * vy) * dt;
  x_(kY) += (s * vx + c * vy) * dt;
  x_(kYaw) = normalizeAngle(yaw + w * dt);
  x_(kVx) += (a.x() + w * vy) * dt;
  x_(kVy) += (a.y() - w * vx) * dt;
  P_ = F * P_ * F.transpose() + Q;
}

template <int M>
void InertialOdometryEkf2d::applyUpdate(const Eigen::Matrix<double, M, 1>& innovation,
                                        const Eigen::Matrix<double, M, kStates>& H,
                                        const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<double, kStates, M> K = P_ * H.transpose() * S.inverse();
  x_ += K * innovation;
  x_(kYaw) = normalizeAngle(x_(kYaw));
  x_(kCloneYaw) = normalizeAngle(x_(kCloneYaw));
  // Joseph form keeps P symmetric and positive.
  const Matrix I_KH = Matrix::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
}

void InertialOdometryEkf2d::updateWheelDisplacement(const Pose2& delta, const Eigen::Matrix2d& R) {
  // h = R(clone yaw)^T (p - p_clone): the displacement in the clone's body frame.
  const double c = std::cos(x_(kCloneYaw)), s = std::sin(x_(kCloneYaw));
  const Eigen::Vector2d dp = x_.segment<2>(kX) - x_.segment<2>(kCloneX);
  const Eigen::Vector2d predicted(c * dp.x() + s * dp.y(), -s * dp.x() + c * dp.y());
  Eigen::Matrix<double, 2, kStates> H = Eigen::Matrix<double, 2, kStates>::Zero();
  H(0, kX) = c;
  H(0, kY) = s;
  H(1, kX) = -s;
  H(1, kY) = c;
  H.block<2, 2>(0, kCloneX) = -H.block<2, 2>(0, kX);
  H(0, kCloneYaw) = predicted.y();
  H(1, kCloneYaw) = -predicted.x();
  applyUpdate<2>(Eigen::Vector2d(delta.x, delta.y) - predicted, H, R);
  clonePose();
}

bool InertialOdometryEkf2d::updatePose(const Pose2& z, const Eigen::Matrix3d& R, double gate) {
  Eigen::Matrix<double, 3, kStates> H = Eigen::Matrix<double, 3, kStates>::Zero();
  H.leftCols<3>().setIdentity();
  const Eigen::Vector3d innovation(z.x - x_(kX), z.y - x_(kY), normalizeAngle(z.yaw - x_(kYaw)));
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + R;
  if (innovation.dot(S.inverse() * innovation) > gate) return false;
  applyUpdate<3>(innovation, H, R);
  return true;
}

}  // namespace slamsim::core
