#pragma once

#include "sim/Scene.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/odometry/MecanumKinematics.h"

namespace slamsim::sim {

// Turns a body twist into wheel-speed commands for the robot's four velocity servos through
// Mecanum inverse kinematics. Wheel speeds beyond the motor limit scale the whole twist down,
// so the direction of motion is kept.
class MecanumDrive {
 public:
  explicit MecanumDrive(Scene& scene);

  // Writes the actuator controls; returns the wheel speeds actually commanded.
  core::WheelSpeeds command(const core::Twist2& twist);

 private:
  Scene& scene_;
  core::MecanumKinematics kinematics_;
  double max_wheel_speed_;
};

}  // namespace slamsim::sim
