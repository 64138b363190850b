#pragma once

#include "slam_core/odometry/OdometryModel.h"

namespace slamsim::core {

// The simulated Mecanum base's odometry noise, measured on its runs: each part of an increment
// is uncertain in proportion to the distance and angle travelled; strafing relies on roller
// slip and is trusted half as much as driving forward; and driving straight the rollers wobble
// the base in yaw by what the wheels never see, 1 mrad per cm.
class MecanumOdometryModel : public OdometryModel {
 public:
  DriveKind kind() const override { return DriveKind::kMecanum; }
  Eigen::Matrix3d covariance(const Pose2& delta) const override;
};

}  // namespace slamsim::core
