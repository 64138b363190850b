#pragma once

#include <Eigen/Core>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// How a base moves, which decides how its wheel odometry errs: a Mecanum base can strafe on
// its rollers; a differential drive cannot move sideways at all.
enum class DriveKind { kMecanum, kDifferential };

inline const char* driveKindName(DriveKind kind) {
  return kind == DriveKind::kDifferential ? "differential" : "mecanum";
}

// The noise of a wheel-odometry increment: the covariance, in the body frame of the increment's
// start (x forward, y left, yaw), of the increment `delta` the wheels reported. A filter
// predicts with `delta` itself; the model says how far to trust each part of it.
class OdometryModel {
 public:
  virtual ~OdometryModel() = default;
  virtual DriveKind kind() const = 0;
  virtual Eigen::Matrix3d covariance(const Pose2& delta) const = 0;
};

}  // namespace slamsim::core
