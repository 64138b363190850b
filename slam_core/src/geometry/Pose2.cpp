#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

double normalizeAngle(double angle) {
  const double two_pi = 2.0 * M_PI;
  double wrapped = std::fmod(angle + M_PI, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  return wrapped - M_PI;
}

Pose2 Pose2::compose(const Pose2& other) const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {x + c * other.x - s * other.y, y + s * other.x + c * other.y,
          normalizeAngle(yaw + other.yaw)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {-c * x - s * y, s * x - c * y, normalizeAngle(-yaw)};
}

Pose2 sensorMotion(const Twist2& v, double tau, const Pose2& sensor_in_base) {
  const Pose2 base_motion{v.vx * tau, v.vy * tau, v.wz * tau};
  return sensor_in_base.inverse().compose(base_motion).compose(sensor_in_base);
}

}  // namespace slamsim::core
