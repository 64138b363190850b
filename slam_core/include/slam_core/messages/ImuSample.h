#pragma once

#include <Eigen/Core>

namespace slamsim::core {

// Specific force (m/s^2; +g on z when level and at rest) and angular rate (rad/s), both in the
// IMU frame.
struct ImuSample {
  double time = 0.0;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
};

}  // namespace slamsim::core
