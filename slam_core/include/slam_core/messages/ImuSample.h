#pragma once

#include <Eigen/Core>

namespace slamsim::core {

// Specific force (m/s^2; +g on z when level and at rest) and angular rate (rad/s), both in the
// IMU frame.
struct ImuSample {
  // The kind's name in files and messages, its description, and its SLAM input log tag.
  static constexpr const char* kKindName = "imu";
  static constexpr const char* kKindDescription = "an IMU";
  static constexpr char kLogTag = 'I';
  double time = 0.0;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();

  // When it was measured.
  double stamp() const { return time; }

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.accel);
    visit(s.gyro);
  }
};

}  // namespace slamsim::core
