#pragma once

#include <cmath>

namespace slamsim::core {

// Wraps an angle into [-pi, pi).
double normalizeAngle(double angle);

// A rigid motion in the plane: rotation by yaw, then translation by (x, y).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  // this ∘ other: `other` expressed in this pose's frame, returned in the parent frame.
  Pose2 compose(const Pose2& other) const;
  Pose2 inverse() const;
  // The pose of `other` seen from this pose: inverse() ∘ other.
  Pose2 between(const Pose2& other) const { return inverse().compose(other); }
  double distanceTo(const Pose2& other) const { return std::hypot(other.x - x, other.y - y); }
};

// Body-frame velocity of a planar robot: forward, left, counter-clockwise.
struct Twist2 {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

// The motion of a sensor mounted at `sensor_in_base` over `tau` seconds of the base moving at a
// constant body velocity, seen from the sensor's start pose: L^-1 * B(tau) * L. What de-skewing
// a rotating scanner's beams needs.
Pose2 sensorMotion(const Twist2& base_velocity, double tau, const Pose2& sensor_in_base);

}  // namespace slamsim::core
