#include "slam_core/odometry/WheelOdometry.h"

#include <cmath>

namespace slamsim::core {

WheelOdometry::WheelOdometry(const MecanumKinematics& kinematics, const Pose2& start)
    : kinematics_(kinematics), pose_(start) {}

void WheelOdometry::update(const WheelEncoderSample& sample) {
  if (!has_previous_) {
    has_previous_ = true;
    previous_time_ = sample.time;
    previous_ticks_ = sample.ticks;
    return;
  }
  WheelSpeeds angles{};
  for (int i = 0; i < 4; ++i) {
    angles[i] = 2.0 * M_PI * static_cast<double>(sample.ticks[i] - previous_ticks_[i]) /
                sample.ticks_per_rev;
  }
  // Forward kinematics is linear, so wheel angle increments give the body displacement.
  const Twist2 d = kinematics_.forward(angles);
  const double mid_yaw = pose_.yaw + 0.5 * d.wz;
  pose_.x += std::cos(mid_yaw) * d.vx - std::sin(mid_yaw) * d.vy;
  pose_.y += std::sin(mid_yaw) * d.vx + std::cos(mid_yaw) * d.vy;
  pose_.yaw = normalizeAngle(pose_.yaw + d.wz);
  const double dt = sample.time - previous_time_;
  velocity_ = dt > 0.0 ? Twist2{d.vx / dt, d.vy / dt, d.wz / dt} : Twist2{};
  previous_time_ = sample.time;
  previous_ticks_ = sample.ticks;
}

}  // namespace slamsim::core
