#include "slam_core/odometry/MecanumKinematics.h"

#include <stdexcept>

namespace slamsim::core {

MecanumKinematics::MecanumKinematics(double wheel_radius, double lx, double ly)
    : wheel_radius_(wheel_radius), lx_(lx), ly_(ly) {
  if (!(wheel_radius > 0.0) || !(lx > 0.0) || !(ly > 0.0)) {
    throw std::invalid_argument("MecanumKinematics: wheel radius, lx and ly must be positive");
  }
}

WheelSpeeds MecanumKinematics::inverse(const Twist2& t) const {
  const double k = lx_ + ly_;
  const double r = wheel_radius_;
  return {(t.vx - t.vy - k * t.wz) / r, (t.vx + t.vy + k * t.wz) / r, (t.vx + t.vy - k * t.wz) / r,
          (t.vx - t.vy + k * t.wz) / r};
}

Twist2 MecanumKinematics::forward(const WheelSpeeds& w) const {
  // Pseudo-inverse of the 4x3 inverse-kinematics matrix; its rows are orthogonal in pairs,
  // so the fit reduces to these sums.
  const double r = wheel_radius_;
  const double k = lx_ + ly_;
  Twist2 t;
  t.vx = r * (w[kFrontLeft] + w[kFrontRight] + w[kRearLeft] + w[kRearRight]) / 4.0;
  t.vy = r * (-w[kFrontLeft] + w[kFrontRight] + w[kRearLeft] - w[kRearRight]) / 4.0;
  t.wz = r * (-w[kFrontLeft] + w[kFrontRight] - w[kRearLeft] + w[kRearRight]) / (4.0 * k);
  return t;
}

}  // namespace slamsim::core
